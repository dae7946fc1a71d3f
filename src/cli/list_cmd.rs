//! `rubgen list`: the recipes, built-in and from a recipe file, with their
//! descriptions and sources.

use super::BadInput;
use anyhow::Result;
use rubgen::pipeline::built_in_recipes;
use std::path::PathBuf;

/// Arguments of `rubgen list`.
#[derive(Debug, clap::Args)]
pub struct ListArgs {
    /// A recipe file laid over the built-in recipes (as for `generate`).
    #[arg(long, value_name = "FILE")]
    pub recipes: Option<PathBuf>,
}

/// Run `rubgen list`: one line per recipe, name, source and description.
pub fn run(args: &ListArgs) -> Result<()> {
    let book = built_in_recipes::recipe_book(args.recipes.as_deref())
        .map_err(|e| BadInput(e.to_string()))?;
    let list = book.list();
    let width = list.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
    let sources: Vec<String> = list
        .iter()
        .map(|(n, _)| {
            book.origin(n)
                .map(|p| p.display().to_string())
                .unwrap_or_default()
        })
        .collect();
    let source_width = sources.iter().map(String::len).max().unwrap_or(0);
    for ((name, description), source) in list.iter().zip(&sources) {
        println!("{name:width$}  {source:source_width$}  {description}");
    }
    Ok(())
}
