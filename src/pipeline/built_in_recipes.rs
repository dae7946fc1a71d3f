//! The recipes compiled into the binary: the repository's `datasets.toml`,
//! so that `rubgen generate quickstart` works from any directory after
//! `cargo install`. A user's `--recipes FILE` is laid over them: its
//! recipes are added, and replace built-in ones of the same name.

use generators::{RecipeBook, RecipeError};
use std::path::Path;

/// The text of `datasets.toml` at build time.
pub const BUILT_IN_RECIPES_TOML: &str = include_str!("../../datasets.toml");

/// How the built-in recipes are named as a source (in `rubgen list` and in
/// errors).
pub const BUILT_IN_SOURCE: &str = "built-in";

/// The built-in recipes.
pub fn built_in() -> RecipeBook {
    RecipeBook::from_toml_str(BUILT_IN_RECIPES_TOML, BUILT_IN_SOURCE)
        .expect("the built-in datasets.toml is valid (checked by the test suite)")
}

/// The built-in recipes, with `file`'s laid over them when one is given.
pub fn recipe_book(file: Option<&Path>) -> Result<RecipeBook, RecipeError> {
    let base = built_in();
    match file {
        Some(f) => Ok(base.overlay(RecipeBook::load(f)?)),
        None => Ok(base),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The embedded file parses and carries the documented recipes, each
    /// from the built-in source.
    #[test]
    fn built_in_recipes_parse() {
        let book = built_in();
        for name in ["quickstart", "train-10k", "fixtures", "paper-concentric"] {
            assert!(book.get(name).is_ok(), "{name}");
            assert_eq!(book.origin(name), Some(Path::new(BUILT_IN_SOURCE)));
        }
    }
}
