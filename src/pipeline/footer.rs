//! Footer key-value metadata of every dataset Parquet file.

use super::labels::taxonomy_json;
use super::rows::{FEATURES_SCHEMA_VERSION, features_column_roles};
use super::window_features::definitions_json;
use generators::Recipe;

/// Git commit of this build, from the build script (`build.rs`): the
/// commit of the checkout it was built from, `RUBGEN_GIT_HASH` when the
/// build environment sets it, else `unknown`.
pub fn git_hash() -> &'static str {
    env!("RUBGEN_GIT_HASH")
}

/// The footer of the files of `recipe_name` / `recipe` (TOML `recipe_toml`).
pub fn footer(
    recipe_name: &str,
    recipe: &Recipe,
    recipe_toml: &str,
    table: &str,
    shard: &str,
) -> Vec<(String, String)> {
    let kv = |k: &str, v: String| (format!("rubgen.{k}"), v);
    let mut meta = vec![
        kv("schema_version", FEATURES_SCHEMA_VERSION.into()),
        kv("version", env!("CARGO_PKG_VERSION").into()),
        kv("git_hash", git_hash().into()),
        kv("table", table.into()),
        kv("shard", shard.into()),
        kv("recipe_name", recipe_name.into()),
        kv("recipe_toml", recipe_toml.into()),
        kv("seed", recipe.seed.to_string()),
        kv("label_taxonomy", taxonomy_json().to_string()),
        kv("feature_definitions", definitions_json(recipe).to_string()),
    ];
    if table == "features" {
        meta.push(kv("column_roles", column_roles_json(recipe)));
    }
    meta
}

/// `{"column": "role", ...}` for every features column
/// ([`super::rows::ColumnRole`]), in table order (written out by hand:
/// serde_json's map would sort the keys).
pub fn column_roles_json(recipe: &Recipe) -> String {
    let entries: Vec<String> = features_column_roles(recipe)
        .into_iter()
        .map(|(name, role)| format!("{}:\"{}\"", serde_json::Value::from(name), role.as_str()))
        .collect();
    format!("{{{}}}", entries.join(","))
}
