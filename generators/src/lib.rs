//! # rubgen-generators — what rubgen simulates and how it is measured
//!
//! Everything that decides *which* scenarios run and *what the sensors
//! read*, and nothing that runs them (no solver code):
//!
//! * [`recipe`]: the `datasets.toml` schema ([`Recipe`], [`RecipeBook`]),
//!   units in key names, unknown keys refused, [`Recipe::validate`] before
//!   any work with errors naming file, recipe, key, value and allowed range;
//! * [`distribution`]: fixed, uniform, log-uniform, truncated normal,
//!   weighted choice, all as quantile functions;
//! * [`sampling`]: plain random or Latin hypercube, [`sample_scenario`] →
//!   [`ScenarioParams`] (flat, SI), class-balance helpers;
//! * [`seeding`]: every stream a ChaCha8 generator keyed by
//!   `(master seed, purpose, attempt)` on stream `scenario index`;
//! * [`shards`] and [`splits`]: `--shard K/N` blocks and train/validation/test
//!   assignment by scenario;
//! * [`sensors`], [`antialias`], [`windows`], [`noise`], [`measurement`]:
//!   probes, casing sensors, keyphasor, decimation, analysis windows,
//!   white/pink noise, the absolute noise floor, ADC, runout, speed
//!   fluctuation, each recordable as flat columns ([`Columns`]);
//!   [`chain::record`] runs the whole chain on the solver's motion.
//!
//! Every default lives in [`defaults`] with its reason.
//!
//! ## How the pipeline uses it
//!
//! 1. [`RecipeBook::load`] the file (every recipe validated; map any
//!    [`RecipeError`] to exit code 2), [`RecipeBook::get`] the recipe,
//!    [`Recipe::with_overrides`] for `--seed` / `--scenarios`.
//! 2. [`shard_indices`] for `--shard K/N`; one [`Sampler`] per worker.
//! 3. Per slot i: [`Sampler::sample`] → [`ScenarioParams`] for the solver
//!    (under `balance = rejection`: [`Sampler::sample_attempt`] for
//!    attempts 0, 1, … until the regime equals
//!    [`ScenarioParams::balance_target`] or `max_attempts` is spent).
//! 4. Simulate `settle_s`, then `record_s` plus [`chain::margin_samples`]
//!    at each end; [`chain::record`] with [`Sampler::measurement`] gives
//!    the recorded channels at the output rate; cut them with
//!    [`windows::window_ranges`] ([`Recipe::output_plan`] has the sizes).
//! 5. Split: [`assign_split_streaming`], [`assign_split_blocked`] (strata
//!    known in advance) or [`assign_splits_stratified`] (at finalize).
//! 6. Row columns: [`ScenarioParams`]`::columns("")` and
//!    `categorical_columns()`, [`Measurement`]`::columns("")`.
//!
//! ```
//! use generators::{Columns, RecipeBook, Sampler, shard_indices};
//!
//! let text = r#"
//! [recipes.demo]
//! description = "speed sweep on the rigid ring"
//! scenarios = 12
//! seed = 7
//! sampling = "latin-hypercube"
//! model = "rigid-ring"
//! [recipes.demo.operation]
//! speed_hz = { dist = "uniform", min = 40.0, max = 110.0 }
//! "#;
//! let book = RecipeBook::from_toml_str(text, "inline.toml").unwrap();
//! let recipe = book.get("demo").unwrap();
//! let sampler = Sampler::new(recipe);
//!
//! // Shard 1 of 3 is scenarios 4..8; scenario 5 is the same whoever samples it.
//! let shard = shard_indices(recipe.scenarios, 1, 3).unwrap();
//! assert_eq!(shard, 4..8);
//! let p = sampler.sample(5);
//! assert_eq!(p, generators::sample_scenario(recipe, 5));
//! assert!((40.0..=110.0).contains(&p.speed_hz));
//! assert_eq!(p.clearance_m, generators::defaults::CLEARANCE_M);
//!
//! // Flat, unit-named columns for the Parquet row.
//! let cols = p.columns("");
//! assert!(cols.iter().any(|(name, v)| name == "speed_hz" && *v == p.speed_hz));
//!
//! // A bad recipe is refused with file, recipe, key, value and range.
//! let bad = text.replace("min = 40.0, max = 110.0", "min = 110.0, max = 40.0");
//! let err = RecipeBook::from_toml_str(&bad, "inline.toml").unwrap_err().to_string();
//! assert!(err.contains("inline.toml") && err.contains("demo") && err.contains("operation.speed_hz"));
//! ```

#![warn(missing_docs)]

pub mod ambient;
pub mod antialias;
pub mod categories;
pub mod chain;
pub mod columns;
pub mod defaults;
pub mod distribution;
pub mod error;
pub mod measurement;
pub mod noise;
pub mod normal;
pub mod recipe;
pub mod sampling;
pub mod scenario;
pub mod seeding;
pub mod sensors;
pub mod shards;
pub mod splits;
pub mod windows;

pub use categories::{BoundaryCondition, CasingQuantity, Model, Mounting, RunoutKind, Sampling};
pub use columns::Columns;
pub use distribution::{Categorical, Distribution};
pub use error::{Problem, RecipeError, ShardError};
pub use measurement::{ChannelNoise, Measurement};
pub use recipe::{Balance, OutputPlan, Recipe, RecipeBook};
pub use sampling::{Sampler, rejection_target, sample_scenario, stratum_cell};
pub use scenario::ScenarioParams;
pub use seeding::Purpose;
pub use shards::shard_indices;
pub use splits::{Split, assign_split_blocked, assign_split_streaming, assign_splits_stratified};

/// One-line statement of this crate's role.
pub const CRATE_ROLE: &str = "scenario sampling, sensors and noise";
