//! Reading `datasets.toml`: every recipe parsed and validated before any
//! work, errors naming the file, recipe, key, value and allowed range.

use super::{Balance, Recipe};
use crate::error::RecipeError;
use serde_path_to_error::Segment;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Recipes by name, validated, each with the source it came from (a file,
/// or a label such as the built-in recipes'); [`RecipeBook::overlay`]
/// stacks one book over another.
#[derive(Debug, Clone, PartialEq)]
pub struct RecipeBook {
    file: PathBuf,
    recipes: BTreeMap<String, Recipe>,
    sources: BTreeMap<String, String>,
    origins: BTreeMap<String, PathBuf>,
}

impl RecipeBook {
    /// Reads, parses and validates every recipe of `file`.
    pub fn load(file: impl AsRef<Path>) -> Result<RecipeBook, RecipeError> {
        let file = file.as_ref().to_path_buf();
        let text = std::fs::read_to_string(&file).map_err(|source| RecipeError::Read {
            looked_at: std::path::absolute(&file)
                .unwrap_or_else(|_| file.clone())
                .display()
                .to_string(),
            file: file.clone(),
            source,
        })?;
        Self::from_toml_str(&text, file)
    }

    /// Parses and validates recipes from `text`; `file` names the source
    /// in errors.
    pub fn from_toml_str(text: &str, file: impl Into<PathBuf>) -> Result<RecipeBook, RecipeError> {
        let file = file.into();
        let mut table: toml::Table =
            text.parse()
                .map_err(|e: toml::de::Error| RecipeError::Syntax {
                    file: file.clone(),
                    message: e.to_string(),
                })?;
        if let Some(key) = table.keys().find(|k| *k != "recipes") {
            return Err(RecipeError::TopLevel {
                file,
                key: key.clone(),
            });
        }
        let recipes = match table.remove("recipes") {
            Some(toml::Value::Table(t)) => t,
            Some(_) => {
                return Err(RecipeError::TopLevel {
                    file,
                    key: "recipes".into(),
                });
            }
            None => toml::Table::new(),
        };
        let mut book = RecipeBook {
            file: file.clone(),
            recipes: BTreeMap::new(),
            sources: BTreeMap::new(),
            origins: BTreeMap::new(),
        };
        for (name, value) in recipes {
            let mut recipe = parse_one(&file, &name, &value)?;
            recipe.validate().map_err(|problem| RecipeError::Invalid {
                file: file.clone(),
                recipe: name.clone(),
                problem: Box::new(problem),
            })?;
            recipe.write_out_defaults();
            recipe.proposal_recipes = proposal_recipes(&file, &name, &value, &recipe)?;
            // A table parsed from TOML always serialises back to TOML.
            let source = toml::to_string(&value).unwrap_or_default();
            book.sources.insert(name.clone(), source);
            book.origins.insert(name.clone(), file.clone());
            book.recipes.insert(name, recipe);
        }
        Ok(book)
    }

    /// The source the recipes came from (for an overlaid book, every
    /// source, `+`-separated, the overriding one last).
    pub fn file(&self) -> &Path {
        &self.file
    }

    /// `top`'s recipes added to this book's, replacing any of the same
    /// name: the built-in recipes with a user's file over them.
    pub fn overlay(mut self, top: RecipeBook) -> RecipeBook {
        self.file = PathBuf::from(format!("{} + {}", self.file.display(), top.file.display()));
        self.recipes.extend(top.recipes);
        self.sources.extend(top.sources);
        self.origins.extend(top.origins);
        self
    }

    /// Where the named recipe came from.
    pub fn origin(&self, name: &str) -> Option<&Path> {
        self.origins.get(name).map(PathBuf::as_path)
    }

    /// The recipe names, sorted.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.recipes.keys().map(String::as_str)
    }

    /// `(name, description)` pairs for `rubgen list`.
    pub fn list(&self) -> Vec<(&str, &str)> {
        self.recipes
            .iter()
            .map(|(n, r)| (n.as_str(), r.description.as_str()))
            .collect()
    }

    /// The named recipe.
    pub fn get(&self, name: &str) -> Result<&Recipe, RecipeError> {
        self.recipes
            .get(name)
            .ok_or_else(|| RecipeError::UnknownRecipe {
                file: self.file.clone(),
                recipe: name.to_string(),
                suggestion: self
                    .closest_name(name)
                    .map(|n| format!("; did you mean `{n}`?"))
                    .unwrap_or_default(),
                available: self.recipes.keys().cloned().collect::<Vec<_>>().join(", "),
            })
    }

    /// The recipe name closest to `name` by edit distance, if it is close:
    /// at most a third of the longer name's characters changed (a typo or
    /// two, not another word).
    fn closest_name(&self, name: &str) -> Option<&str> {
        self.recipes
            .keys()
            .map(|k| (strsim::levenshtein(k, name), k))
            .filter(|(d, k)| 3 * d <= k.chars().count().max(name.chars().count()))
            .min()
            .map(|(_, k)| k.as_str())
    }

    /// The recipe's table as written (re-serialised TOML, without the
    /// defaults filled in), for the Parquet footer.
    pub fn source(&self, name: &str) -> Option<&str> {
        self.sources.get(name).map(String::as_str)
    }
}

/// Deserialises one recipe, turning a schema error into one that names the
/// key path and the value found there.
/// Sections a class proposal may replace keys of.
const PROPOSAL_SECTIONS: [&str; 5] = ["model", "rotor", "casing", "contact", "operation"];

/// The per-class proposal recipes of `recipe` (parsed from `value`): the
/// recipe's table with each proposal's keys merged over it, parsed and
/// validated like a recipe of its own (named `NAME.balance.proposals.CLASS`
/// in errors).
fn proposal_recipes(
    file: &Path,
    name: &str,
    value: &toml::Value,
    recipe: &Recipe,
) -> Result<BTreeMap<String, Recipe>, RecipeError> {
    let Balance::Rejection {
        proposals, classes, ..
    } = &recipe.balance
    else {
        return Ok(BTreeMap::new());
    };
    let invalid = |problem: crate::Problem| RecipeError::Invalid {
        file: file.to_path_buf(),
        recipe: name.to_string(),
        problem: Box::new(problem),
    };
    let mut out = BTreeMap::new();
    for (class, table) in proposals {
        let key = format!("balance.proposals.{class}");
        if !classes.contains(class) {
            return Err(invalid(crate::Problem {
                key,
                value: class.clone(),
                allowed: format!("one of the target classes {classes:?}"),
                reason: "a proposal for a class the recipe does not aim at".into(),
            }));
        }
        if let Some(k) = table
            .keys()
            .find(|k| !PROPOSAL_SECTIONS.contains(&k.as_str()))
        {
            return Err(invalid(crate::Problem {
                key: format!("{key}.{k}"),
                value: k.clone(),
                allowed: format!("{PROPOSAL_SECTIONS:?}"),
                reason: "a proposal replaces parameter distributions only".into(),
            }));
        }
        let mut merged = value.as_table().cloned().unwrap_or_default();
        merged.remove("balance");
        merge_tables(&mut merged, table);
        // Errors name the recipe and the key under `balance.proposals.CLASS`.
        let proposal = parse_one(file, name, &toml::Value::Table(merged)).map_err(|e| match e {
            RecipeError::Schema {
                file,
                recipe,
                key: k,
                value,
                message,
            } => RecipeError::Schema {
                file,
                recipe,
                key: format!("{key}.{k}"),
                value,
                message,
            },
            other => other,
        })?;
        proposal.validate().map_err(|mut problem| {
            problem.key = format!("{key}.{}", problem.key);
            invalid(problem)
        })?;
        out.insert(class.clone(), proposal);
    }
    Ok(out)
}

/// Merge `over` into `base`: sub-tables merge key by key, anything else
/// replaces.
fn merge_tables(base: &mut toml::Table, over: &toml::Table) {
    for (k, v) in over {
        match (base.get_mut(k), v) {
            (Some(toml::Value::Table(b)), toml::Value::Table(o)) => merge_tables(b, o),
            _ => {
                base.insert(k.clone(), v.clone());
            }
        }
    }
}

fn parse_one(file: &Path, name: &str, value: &toml::Value) -> Result<Recipe, RecipeError> {
    serde_path_to_error::deserialize(value.clone()).map_err(|err| {
        let message = err.inner().to_string();
        let mut segments: Vec<String> = err
            .path()
            .iter()
            .filter_map(|s| match s {
                Segment::Map { key } => Some(key.clone()),
                Segment::Seq { index } => Some(index.to_string()),
                _ => None,
            })
            .collect();
        if let Some(unknown) = unknown_field(&message)
            && segments.last().map(String::as_str) != Some(unknown)
        {
            segments.push(unknown.to_string());
        }
        let found = lookup(value, &segments);
        let key = if segments.is_empty() {
            "(recipe)".to_string()
        } else {
            segments.join(".")
        };
        RecipeError::Schema {
            file: file.to_path_buf(),
            recipe: name.to_string(),
            key,
            value: found.map_or_else(|| "(missing)".to_string(), |v| v.to_string()),
            message,
        }
    })
}

/// The field name of a serde "unknown field `x`" or "missing field `x`"
/// message (the path then stops at the enclosing table).
fn unknown_field(message: &str) -> Option<&str> {
    let rest = message
        .strip_prefix("unknown field `")
        .or_else(|| message.strip_prefix("missing field `"))?;
    rest.split('`').next()
}

/// The value at a key path (map keys or sequence indices).
fn lookup<'a>(value: &'a toml::Value, path: &[String]) -> Option<&'a toml::Value> {
    path.iter().try_fold(value, |v, seg| match v {
        toml::Value::Table(t) => t.get(seg),
        toml::Value::Array(a) => seg.parse::<usize>().ok().and_then(|i| a.get(i)),
        _ => None,
    })
}
