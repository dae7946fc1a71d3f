//! `rubgen bench`: simulated seconds per wall second of one scenario, on
//! one thread (the solver has no parallelism inside a run), for the rigid
//! ring and the flexible casing at 70 Hz in a rubbing state.
//!
//! The two scenarios are the library's
//! ([`rubgen::pipeline::bench_scenarios`]).
//!
//! The casing model's construction (reduction, cached per process, and
//! the solver's modal plant) is timed separately from the stepping.
//! Release builds only give meaningful figures.
//!
//! Each model runs `--repeats` times and the figure is the median rate,
//! with the slowest and fastest repeat beside it: on a shared 2-core
//! machine one rigid-ring run (a few tens of ms) varies by up to 2× from
//! one run to the next, so a single run says little.

use super::BadInput;
use super::scenario_args::rub_error;
use rubgen::model::casing::{CasingParams, reduced_casing};
use rubgen::pipeline::bench_scenarios::{
    self, BENCH_FRICTION, BENCH_RING_STIFFNESS_N_PER_M, BENCH_SPEED_HZ,
};
use rubgen::solve::rub::{CasingPlant, DEFAULT_DT_S, RubRun, RubScenario, defaults, simulate};
use std::time::Instant;

/// Arguments of `rubgen bench`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Simulated duration of each run, s.
    #[arg(
        long,
        default_value_t = 3.0,
        value_name = "S",
        allow_negative_numbers = true
    )]
    duration_s: f64,
    /// Time step, s.
    #[arg(long, default_value_t = DEFAULT_DT_S, value_name = "S", allow_negative_numbers = true)]
    dt_s: f64,
    /// Runs per model; the figure is the median rate (1..=50).
    #[arg(long, default_value_t = 5, value_name = "N")]
    repeats: usize,
    /// Print the figures as one JSON object.
    #[arg(long)]
    json: bool,
}

/// The rates (simulated s per wall s) of the repeats of one model, sorted.
#[derive(Debug, serde::Serialize)]
struct Rates {
    median: f64,
    slowest: f64,
    fastest: f64,
}

impl Rates {
    /// From the per-repeat rates.
    fn of(mut rates: Vec<f64>) -> Self {
        rates.sort_by(f64::total_cmp);
        let n = rates.len();
        let median = if n % 2 == 1 {
            rates[n / 2]
        } else {
            0.5 * (rates[n / 2 - 1] + rates[n / 2])
        };
        Rates {
            median,
            slowest: rates[0],
            fastest: rates[n - 1],
        }
    }
}

/// `repeats` timed runs of `sc`: the last run's figures, and every run's
/// rate with `overhead_s` (time that is not stepping) taken off its wall
/// time.
fn repeated(sc: &RubScenario, repeats: usize, overhead_s: f64) -> anyhow::Result<(Timed, Rates)> {
    let mut rates = Vec::with_capacity(repeats);
    let mut last = None;
    for _ in 0..repeats {
        let t = timed(sc)?;
        rates.push(t.simulated_s / (t.wall_s - overhead_s).max(f64::MIN_POSITIVE));
        last = Some(t);
    }
    Ok((last.expect("at least one repeat"), Rates::of(rates)))
}

/// One timed run.
#[derive(Debug, serde::Serialize)]
struct Timed {
    wall_s: f64,
    simulated_s: f64,
    contact_fraction: f64,
    regime: &'static str,
    max_whirl_radius_m: f64,
    /// Contact Newton iterations per step.
    newton_iterations_per_step: f64,
    /// Contact Jacobian factorisations per step (flexible casing).
    factorisations_per_step: f64,
    /// Active-set solves that fell back to the exact Jacobian (flexible casing).
    exact_jacobian_fallbacks: usize,
    /// Candidate ring nodes per step (flexible casing).
    contact_candidates_per_step: f64,
    /// Steps re-solved with a wider contact search margin (flexible casing).
    search_widenings: usize,
}

fn timed(sc: &RubScenario) -> anyhow::Result<Timed> {
    let start = Instant::now();
    let run: RubRun = simulate(sc)?;
    let wall_s = start.elapsed().as_secs_f64();
    Ok(Timed {
        wall_s,
        simulated_s: run.stats.simulated_s,
        contact_fraction: run.truth.contact_fraction,
        regime: run.truth.regime.as_str(),
        max_whirl_radius_m: run.truth.max_whirl_radius_m,
        newton_iterations_per_step: run.stats.newton_iterations as f64 / run.stats.steps as f64,
        factorisations_per_step: run.stats.jacobian_factorisations as f64 / run.stats.steps as f64,
        exact_jacobian_fallbacks: run.stats.exact_jacobian_fallbacks,
        contact_candidates_per_step: run.stats.contact_candidates as f64 / run.stats.steps as f64,
        search_widenings: run.stats.search_widenings,
    })
}

/// Run `rubgen bench`.
pub fn run(args: &BenchArgs) -> anyhow::Result<()> {
    let d = args.duration_s;
    if !(d.is_finite() && d > 0.0 && d <= 60.0) {
        return Err(BadInput(format!("--duration-s {d}: expected a value in (0, 60]")).into());
    }
    if !(1..=50).contains(&args.repeats) {
        return Err(BadInput(format!(
            "--repeats {}: expected a value in 1..=50",
            args.repeats
        ))
        .into());
    }
    let ring_scenario = bench_scenarios::rigid_ring(args.duration_s, args.dt_s);
    ring_scenario.validate().map_err(rub_error)?;
    let (ring, ring_rates) = repeated(&ring_scenario, args.repeats, 0.0)?;
    // Casing construction, timed on its own: reduction (cold: the first call
    // in this process), then the solver's modal plant.
    let params = CasingParams::default();
    let t0 = Instant::now();
    let reduced = reduced_casing(&params)?;
    let reduction_s = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let plant = CasingPlant::new(&reduced, params.cutoff_hz, [0.0, 0.0], args.dt_s)?;
    let plant_s = t1.elapsed().as_secs_f64();
    // simulate() reuses the cached reduction but rebuilds the plant.
    let flex_scenario = bench_scenarios::flexible(&params, args.duration_s, args.dt_s);
    let (flex, flex_rates) = repeated(&flex_scenario, args.repeats, plant_s)?;
    let flex_stepping_s = (flex.wall_s - plant_s).max(f64::MIN_POSITIVE);
    let (ring_rate, flex_rate) = (ring_rates.median, flex_rates.median);
    if args.json {
        let v = serde_json::json!({
            "rigid_ring_sim_s_per_wall_s": ring_rate,
            "flexible_sim_s_per_wall_s": flex_rate,
            "flexible_sim_s_per_wall_s_including_plant_build": flex.simulated_s / flex.wall_s,
            "dt_s": args.dt_s,
            "speed_hz": BENCH_SPEED_HZ,
            "threads": 1,
            "repeats": args.repeats,
            "rigid_ring": {
                "rates": ring_rates,
                "run": ring,
                "ring_stiffness_n_per_m": BENCH_RING_STIFFNESS_N_PER_M,
                "clearance_m": defaults::CLEARANCE_M,
                "friction_coefficient": BENCH_FRICTION,
                "unbalance_kgm": defaults::UNBALANCE_KGM,
            },
            "flexible": {
                "rates": flex_rates,
                "run": flex,
                "stepping_wall_s": flex_stepping_s,
                "casing_reduction_wall_s": reduction_s,
                "casing_plant_build_wall_s": plant_s,
                "casing_kept_modes": plant.kept_modes,
                "casing_ring_nodes": plant.nodes,
                "contact_stiffness_n_per_m": defaults::CONTACT_STIFFNESS_N_PER_M,
                "friction_coefficient": BENCH_FRICTION,
                "unbalance_kgm": defaults::UNBALANCE_KGM,
            },
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    println!(
        "rubgen bench: {BENCH_SPEED_HZ} Hz, dt = {} s, {} s simulated per run, one thread, \
         median of {} runs per model (slowest-fastest in brackets)",
        args.dt_s, args.duration_s, args.repeats
    );
    println!(
        "  rigid ring (k {:.0e} N/m, mu {BENCH_FRICTION}): {ring_rate:.1} simulated s per wall s \
         [{:.1}-{:.1}] ({:.3} s wall; contact fraction {:.3}, {}, max whirl {:.2} mm; {:.2} Newton \
         iterations per step)",
        BENCH_RING_STIFFNESS_N_PER_M,
        ring_rates.slowest,
        ring_rates.fastest,
        ring.wall_s,
        ring.contact_fraction,
        ring.regime,
        1e3 * ring.max_whirl_radius_m,
        ring.newton_iterations_per_step
    );
    println!(
        "  flexible casing (mu {BENCH_FRICTION}): {flex_rate:.2} simulated s per wall s stepping \
         [{:.2}-{:.2}] ({:.3} s wall; contact fraction {:.3}, {}, max whirl {:.2} mm; per step {:.2} Newton \
         iterations, {:.2} Jacobian factorisations, {:.1} candidate nodes, {} exact-Jacobian \
         fallbacks, {} steps re-solved with a wider search)",
        flex_rates.slowest,
        flex_rates.fastest,
        flex_stepping_s,
        flex.contact_fraction,
        flex.regime,
        1e3 * flex.max_whirl_radius_m,
        flex.newton_iterations_per_step,
        flex.factorisations_per_step,
        flex.contact_candidates_per_step,
        flex.exact_jacobian_fallbacks,
        flex.search_widenings
    );
    println!(
        "  casing build: reduction {reduction_s:.3} s (cached per process), solver plant {plant_s:.3} s \
         ({} modes kept, {} ring nodes)",
        plant.kept_modes, plant.nodes
    );
    for (name, t) in [("rigid ring", &ring), ("flexible", &flex)] {
        if t.contact_fraction <= 0.0 {
            eprintln!("warning: the {name} bench scenario did not rub");
        }
    }
    Ok(())
}
