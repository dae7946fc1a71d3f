//! Typed errors. Every recipe error names the file and the recipe; problems
//! with a value also name the key, the value and the allowed range, so the
//! CLI can print them as they are (and exit with code 2).

use std::path::PathBuf;

/// One problem with a recipe value: what key, what value, what is allowed
/// and why it was refused. Produced by [`crate::Recipe::validate`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("key `{key}` = {value}: {reason}; allowed: {allowed}")]
pub struct Problem {
    /// Dotted key path inside the recipe (`contact.clearance_m`).
    pub key: String,
    /// The offending value as written (TOML form).
    pub value: String,
    /// The allowed range or set.
    pub allowed: String,
    /// Why it is refused.
    pub reason: String,
}

/// Why a recipe file could not be used.
#[derive(Debug, thiserror::Error)]
pub enum RecipeError {
    /// The file could not be read.
    #[error("{file}: cannot read the recipe file (looked at {looked_at}): {source}")]
    Read {
        /// The file, as given.
        file: PathBuf,
        /// Where it was looked for: the path made absolute against the
        /// current directory.
        looked_at: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not valid TOML (the message has line and column).
    #[error("{file}: not valid TOML: {message}")]
    Syntax {
        /// The file.
        file: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// A top-level key other than `recipes`, or `recipes` not a table.
    #[error("{file}: key `{key}` at the top level: only `[recipes.NAME]` tables are allowed")]
    TopLevel {
        /// The file.
        file: PathBuf,
        /// The key.
        key: String,
    },
    /// The requested recipe is in none of the sources.
    #[error("{file}: no recipe `{recipe}`{suggestion}; available: {available}")]
    UnknownRecipe {
        /// The sources searched (the built-in recipes and any file).
        file: PathBuf,
        /// The requested name.
        recipe: String,
        /// `; did you mean `NAME`?` for a close name, else empty.
        suggestion: String,
        /// The names in the file, comma-separated.
        available: String,
    },
    /// A key the schema does not know, a missing key or a value of the
    /// wrong type.
    #[error("{file}: recipe `{recipe}`: key `{key}` = {value}: {message}")]
    Schema {
        /// The file.
        file: PathBuf,
        /// The recipe.
        recipe: String,
        /// Dotted key path inside the recipe.
        key: String,
        /// The value found there (TOML form), or `(missing)`.
        value: String,
        /// The schema's message (it lists the allowed keys or type).
        message: String,
    },
    /// A value that parses but is not allowed.
    #[error("{file}: recipe `{recipe}`: {problem}")]
    Invalid {
        /// The file.
        file: PathBuf,
        /// The recipe.
        recipe: String,
        /// The problem (boxed: it keeps `Result<_, RecipeError>` small).
        problem: Box<Problem>,
    },
}

/// A bad `--shard K/N` request.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ShardError {
    /// N = 0.
    #[error("shard count is 0; allowed: N ≥ 1")]
    ZeroShards,
    /// K ≥ N.
    #[error("shard {shard} of {of}: allowed: 0 ≤ K < {of}")]
    OutOfRange {
        /// K.
        shard: u64,
        /// N.
        of: u64,
    },
}
