//! `rubgen generate RECIPE`: a labelled dataset (or one shard of it) from
//! a named recipe. Every input problem is refused before any scenario runs
//! (exit code 2, nothing written).

use super::BadInput;
use anyhow::Result;
use generators::shard_indices;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rubgen::pipeline::built_in_recipes;
use rubgen::pipeline::dataset::check_output;
use rubgen::pipeline::{
    DEFAULT_CHUNK_SCENARIOS, GenerateOptions, Job, Layout, PipelineError, Resumed, ShardId,
    finalize, generate,
};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `rubgen generate`.
#[derive(Debug, clap::Args)]
pub struct GenerateArgs {
    /// Recipe name (see `rubgen list`).
    pub recipe: String,
    /// A recipe file laid over the built-in recipes: its recipes are added,
    /// and replace built-in ones of the same name (`rubgen list` shows each
    /// recipe's source).
    #[arg(long, value_name = "FILE")]
    pub recipes: Option<PathBuf>,
    /// Output directory (default: datasets/RECIPE).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Override the recipe's master seed.
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Override the recipe's scenario count.
    #[arg(long, value_name = "N")]
    pub scenarios: Option<u64>,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Generate shard K of N only (0-based), e.g. `--shard 2/8`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Keep the finished work of an interrupted run.
    #[arg(long)]
    pub resume: bool,
    /// When --out holds another dataset (another recipe, seed, scenario
    /// count or shard count), remove its files first instead of refusing.
    /// Shards of the same dataset are kept.
    #[arg(long, conflicts_with = "resume")]
    pub overwrite: bool,
    /// Also write the waveform table (on anyway when the recipe's
    /// `output.waveforms` is true).
    #[arg(long)]
    pub waveforms: bool,
    /// Scenarios per resumable chunk (does not change the data; rounded up
    /// to a multiple of 16 for a recipe whose rejection balancing keeps
    /// misses for other slots).
    #[arg(long, hide = true, default_value_t = DEFAULT_CHUNK_SCENARIOS)]
    pub chunk_scenarios: u64,
}

fn bad(msg: String) -> anyhow::Error {
    BadInput(msg).into()
}

/// Parses `K/N`.
fn parse_shard(text: &str) -> Result<ShardId> {
    let parsed = text
        .split_once('/')
        .and_then(|(k, n)| Some((k.trim().parse().ok()?, n.trim().parse().ok()?)));
    let (index, of) = parsed.ok_or_else(|| {
        bad(format!(
            "--shard {text}: expected K/N with integers 0 ≤ K < N"
        ))
    })?;
    Ok(ShardId { index, of })
}

fn pipeline_error(e: PipelineError) -> anyhow::Error {
    match e {
        PipelineError::BadOutput(m) | PipelineError::Resume(m) => bad(m),
        other => anyhow::Error::new(other),
    }
}

fn progress_bar(total: u64) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(
        Some(total),
        if std::io::stderr().is_terminal() {
            ProgressDrawTarget::stderr()
        } else {
            ProgressDrawTarget::hidden()
        },
    );
    if let Ok(style) = ProgressStyle::with_template(
        "{bar:30} {pos}/{len} scenarios  {per_sec}  ETA {eta}  {elapsed}",
    ) {
        bar.set_style(style);
    }
    bar
}

/// Run `rubgen generate`.
pub fn run(args: &GenerateArgs) -> Result<()> {
    let book =
        built_in_recipes::recipe_book(args.recipes.as_deref()).map_err(|e| bad(e.to_string()))?;
    let recipe = book
        .get(&args.recipe)
        .map_err(|e| bad(e.to_string()))?
        .clone()
        .with_overrides(args.seed, args.scenarios)
        .map_err(|p| {
            bad(format!(
                "{}: recipe `{}` (with the command-line overrides): {p}",
                book.origin(&args.recipe).unwrap_or(book.file()).display(),
                args.recipe
            ))
        })?;
    let recipe_toml = recipe.to_toml_string().map_err(|e| {
        bad(format!(
            "--seed {}: {e}; allowed: 0 ..= 9223372036854775807",
            recipe.seed
        ))
    })?;
    let shard = match &args.shard {
        Some(s) => parse_shard(s)?,
        None => ShardId::WHOLE,
    };
    let range = shard_indices(recipe.scenarios, shard.index, shard.of)
        .map_err(|e| bad(format!("--shard {}: {e}", shard_text(shard))))?;
    if args.threads == Some(0) {
        return Err(bad("--threads 0: allowed: N ≥ 1".into()));
    }
    if args.chunk_scenarios == 0 {
        return Err(bad("--chunk-scenarios 0: allowed: N ≥ 1".into()));
    }
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("datasets").join(&args.recipe));
    check_output(&out).map_err(pipeline_error)?;
    let job = Job {
        name: &args.recipe,
        recipe: &recipe,
        recipe_toml,
    };
    let options = GenerateOptions {
        out_dir: out.clone(),
        shard,
        threads: args.threads,
        resume: args.resume,
        chunk_scenarios: args.chunk_scenarios,
        waveforms: args.waveforms,
        overwrite: args.overwrite,
    };
    let bar = progress_bar(range.end - range.start);
    let started = Instant::now();
    let generated = generate(&job, &options, &|n| bar.inc(n)).map_err(pipeline_error)?;
    bar.finish_and_clear();
    let wall_s = started.elapsed().as_secs_f64();
    let c = &generated.manifest.counts;
    let totals = format!(
        "{} rows, {} failed candidates, {} scenarios without rows",
        c.rows, c.failed_candidates, c.scenarios_failed
    );
    let (simulated, note) = match generated.resumed {
        Resumed::Complete => {
            eprintln!(
                "{}: shard {} was already complete ({} scenarios, {totals}); nothing simulated",
                out.display(),
                shard_text(shard),
                c.scenarios
            );
            (0, None)
        }
        Resumed::Chunks {
            kept,
            chunks,
            kept_scenarios,
        } => (
            c.scenarios - kept_scenarios,
            Some(format!(
                "  resumed: {kept} of {chunks} chunks kept ({kept_scenarios} scenarios), the rest simulated"
            )),
        ),
        Resumed::Fresh => (c.scenarios, None),
    };
    if generated.resumed != Resumed::Complete {
        eprintln!(
            "{}: shard {} — {} scenarios ({} candidates) in {wall_s:.1} s ({:.1} scenarios/s simulated), {totals}",
            out.display(),
            shard_text(shard),
            c.scenarios,
            c.candidates,
            simulated as f64 / wall_s.max(1e-9),
        );
    }
    if let Some(note) = note {
        eprintln!("{note}");
    }
    eprintln!("  class counts (scenarios): {:?}", c.class_counts);
    if shard.of == 1 {
        finalize(&Layout::new(&out)).map_err(pipeline_error)?;
        eprintln!("  manifest: {}", Layout::new(&out).manifest().display());
    } else {
        eprintln!(
            "  shard manifest written; run `rubgen finalize {}` once all {} shards are done",
            out.display(),
            shard.of
        );
    }
    Ok(())
}

fn shard_text(s: ShardId) -> String {
    format!("{}/{}", s.index, s.of)
}
