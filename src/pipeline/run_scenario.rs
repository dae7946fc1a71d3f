//! One scenario slot, end to end: sample → simulate (candidate after
//! candidate under rejection balancing) → measurement chain → windows →
//! labels and features → rows; or failure records. Pure function of
//! (recipe, index): no shared state, so thread count and sharding cannot
//! change the result.
//!
//! A candidate whose simulation, or whose measurement and feature stage,
//! panics (a bug) is recorded as a failed candidate like any other
//! ([`catch_panic`]): kind `solver_error` (the failures table's kinds are a
//! fixed dictionary), the panic message as reason, and the run goes on.

use super::failures::Failure;
use super::labels::window_truth;
use super::panic_guard::catch_panic;
use super::rows::{WindowRecord, feature_row};
use super::scenario_build::SimExtent;
use super::slot_group::{Selection, group_of, select_group};
use super::split_plan::split_of;
use super::table::Row;
use super::waveforms::{WindowSignals, waveform_row};
use super::window_features::{
    casing_features, casing_unit, disk_features, housing_features, reference,
};
use crate::solve::rub::{RubError, RubRun, RubScenario, simulate};
use features::FeatureExtractor;
use generators::chain::{Motion, Recorded, record};
use generators::windows::window_ranges;
use generators::{Measurement, Model, Recipe, Sampler, ScenarioParams, Split};
use std::ops::Range;

/// What one slot produced.
#[derive(Debug, Clone)]
pub struct SlotResult {
    /// Slot index.
    pub index: u64,
    /// Its split.
    pub split: Split,
    /// Feature rows (one per window) of the kept candidate; empty if every
    /// candidate failed.
    pub rows: Vec<Row>,
    /// Waveform rows (when the waveform table is on).
    pub waveform_rows: Vec<Row>,
    /// Failed candidates.
    pub failures: Vec<Failure>,
    /// Regime of the kept candidate's analysis window.
    pub regime: Option<&'static str>,
    /// Candidates simulated.
    pub candidates: u32,
    /// Under rejection balancing: did the kept candidate hit its target?
    pub target_met: Option<bool>,
}

/// Shared, read-only context of a run.
#[derive(Debug, Clone)]
pub struct RunContext<'r> {
    /// The recipe.
    pub recipe: &'r Recipe,
    /// Its sampler.
    pub sampler: Sampler<'r>,
    /// Parameter samplers of the per-class proposals (rejection balancing).
    pub proposals: std::collections::BTreeMap<&'r str, Sampler<'r>>,
    /// Simulated extent.
    pub extent: SimExtent,
    /// Also build waveform rows.
    pub waveforms: bool,
}

impl<'r> RunContext<'r> {
    /// The context of a validated recipe.
    pub fn new(recipe: &'r Recipe) -> Self {
        RunContext {
            recipe,
            sampler: Sampler::new(recipe),
            proposals: recipe
                .proposal_recipes
                .iter()
                .map(|(class, r)| (class.as_str(), Sampler::new(r)))
                .collect(),
            extent: SimExtent::of(&recipe.output_plan()),
            waveforms: recipe.output.waveforms,
        }
    }
}

/// The failure kind of a candidate that panicked.
const PANIC_KIND: &str = "solver_error";

/// How a candidate is simulated: [`simulate`] (tests substitute a solver
/// that panics).
pub(super) type Simulator<'s> = &'s dyn Fn(&RubScenario) -> Result<RubRun, RubError>;

/// The "kind" of a candidate stopped because it could no longer be kept
/// ([`RubError::NotWanted`]): not a failure, never recorded as one.
pub(super) const NOT_WANTED: &str = "not_wanted";

fn failure_kind(e: &RubError) -> &'static str {
    match e {
        RubError::NotWanted { .. } => NOT_WANTED,
        RubError::CasingBreach { .. } => "casing_breach",
        RubError::NonFinite { .. } => "non_finite",
        RubError::InvalidParameter { .. } => "invalid_scenario",
        _ => "solver_error",
    }
}

/// A simulated candidate.
pub(super) struct Candidate {
    /// Its parameters (under the identity of the slot that keeps it).
    pub params: ScenarioParams,
    /// The measurement applied to it.
    pub measurement: Measurement,
    /// The run.
    pub run: RubRun,
    /// Linear orbit-to-gap ratio ρ ([`super::severity`]); NaN if unknown.
    pub severity: f64,
    /// The slot whose parameter stream drew it.
    pub source_slot: u64,
}

pub(super) fn failure(p: &ScenarioParams, split: Split, kind: &str, reason: String) -> Failure {
    Failure {
        scenario_id: p.scenario_index,
        attempt: p.attempt,
        split: split.as_str().into(),
        kind: kind.into(),
        reason,
        params: p.clone(),
    }
}

/// The draw `draw` of slot `index`: from the target class's proposal when
/// the recipe has one (keeping the slot's own balance bookkeeping, which
/// depends on the slot only), else from the recipe itself.
pub(super) fn draw_params(
    ctx: &RunContext,
    proposal: Option<&Sampler>,
    index: u64,
    draw: u32,
) -> ScenarioParams {
    let own = ctx.sampler.sample_attempt(index, draw);
    match proposal {
        Some(p) => ScenarioParams {
            balance_target: own.balance_target,
            balance_stratum: own.balance_stratum,
            ..p.sample_attempt(index, draw)
        },
        None => own,
    }
}

/// Runs the slots of `group` (a group of [`generators::Balance::group_slots`] slots,
/// see [`super::slot_group`]) end to end, in slot order.
pub fn run_group(
    ctx: &RunContext,
    group: Range<u64>,
    ex: &mut FeatureExtractor,
) -> Vec<SlotResult> {
    run_group_with(ctx, group, ex, &simulate)
}

/// [`run_group`] with the simulator `sim`.
fn run_group_with(
    ctx: &RunContext,
    group: Range<u64>,
    ex: &mut FeatureExtractor,
    sim: Simulator,
) -> Vec<SlotResult> {
    select_group(ctx, group, sim, |c, split| kept_rows(ctx, &c, split, ex))
        .into_iter()
        .map(slot_result)
        .collect()
}

/// A kept candidate's rows and regime, or the failure of its measurement
/// and feature stage.
type KeptRows = Result<(Vec<Row>, Vec<Row>, &'static str), Box<Failure>>;

fn kept_rows(ctx: &RunContext, c: &Candidate, split: Split, ex: &mut FeatureExtractor) -> KeptRows {
    catch_panic("the measurement and feature stage", || {
        rows_of(ctx, c, split, ex)
    })
    .unwrap_or_else(|reason| Err(Box::new(failure(&c.params, split, PANIC_KIND, reason))))
    .map(|(rows, waveform_rows)| (rows, waveform_rows, c.run.truth.regime.as_str()))
}

/// A slot's result from its selection.
fn slot_result(s: Selection<KeptRows>) -> SlotResult {
    let mut result = SlotResult {
        index: s.index,
        split: s.split,
        rows: Vec::new(),
        waveform_rows: Vec::new(),
        failures: s.failures,
        regime: None,
        candidates: s.candidates,
        target_met: None,
    };
    match s.kept {
        Some(Ok((rows, waveform_rows, regime))) => {
            result.rows = rows;
            result.waveform_rows = waveform_rows;
            result.regime = Some(regime);
            result.target_met = s.target_met;
        }
        Some(Err(f)) => result.failures.push(*f),
        None => {}
    }
    result
}

/// One candidate's run under the panic guard, or the kind and reason of
/// its failure.
pub(super) fn run_candidate(
    sim: Simulator,
    scenario: &RubScenario,
) -> Result<RubRun, (&'static str, String)> {
    match catch_panic("solver", || sim(scenario)) {
        Ok(Ok(run)) => Ok(run),
        Ok(Err(e)) => Err((failure_kind(&e), e.to_string())),
        Err(reason) => Err((PANIC_KIND, reason)),
    }
}

/// The measurement actually applied: on the flexible casing the solver
/// records the first casing sensor node only, so the others are dropped
/// (their feature columns are null). Each channel's noise stream is keyed
/// by its own channel code, so the kept channels are unaffected.
fn recorded_measurement(m: &Measurement, model: Model) -> Measurement {
    let mut m = m.clone();
    if model == Model::Flexible {
        m.casing_nodes.truncate(1);
    }
    m
}

/// The measurement chain on candidate `c`'s record: the recorded (noisy,
/// decimated) signals, the measurement applied, and the simulation sample
/// the record starts at.
fn recording(
    ctx: &RunContext,
    c: &Candidate,
    split: Split,
) -> Result<(Recorded, Measurement, usize), Box<Failure>> {
    let (p, e) = (&c.params, &ctx.extent);
    let sensed = c.run.sensed_history();
    let h = sensed.as_ref();
    let needed = e.needed_samples();
    if h.len() < needed {
        return Err(Box::new(failure(
            p,
            split,
            "short_record",
            format!("the run has {} samples; the record needs {needed}", h.len()),
        )));
    }
    let start = h.len() - needed;
    let casing = (&h.casing_x_m[start..], &h.casing_y_m[start..]);
    let used = recorded_measurement(&c.measurement, p.model);
    let casing_xy: Vec<(&[f64], &[f64])> = used.casing_nodes.iter().map(|_| casing).collect();
    let housing_x: Vec<&[f64]> = h.housing_m.iter().map(|xy| &xy[0][start..]).collect();
    let motion = Motion {
        fs_hz: 1.0 / ctx.recipe.simulation.dt_s,
        start_time_s: h.time_s[start],
        disk_x_m: &h.disk_x_m[start..],
        disk_y_m: &h.disk_y_m[start..],
        casing_xy_m: &casing_xy,
        housing_x_m: &housing_x,
    };
    let rec = record(&used, p, ctx.recipe.seed, e.decimation_factor, &motion);
    Ok((rec, used, start))
}

/// One scenario of a recipe as a dataset holds it, for tests that need
/// rub signals with known labels ([`scenario_sample`]).
#[derive(Debug, Clone)]
pub struct ScenarioSample {
    /// The sampled parameters of the kept candidate (SI units).
    pub params: ScenarioParams,
    /// Its split.
    pub split: Split,
    /// Ground truth over the simulation's analysis window.
    pub truth: crate::solve::rub::GroundTruth,
    /// The measurement applied (sensors, noise, sample rate).
    pub measurement: Measurement,
    /// The recorded signals: disk probes, casing channels, keyphasor
    /// pulses, all at `measurement.sample_rate_hz`, noise included.
    pub signals: Recorded,
}

/// Scenario `index` of `recipe`, simulated as `rubgen generate` does
/// (the same candidates, parameters, noise streams and signals), or the
/// reason its every candidate failed. A pure function of (recipe, index):
/// the route for another project's test that needs rub signals with known
/// labels (README, "Fixtures for other projects' tests").
///
/// ```
/// use rubgen::pipeline::built_in_recipes::built_in;
/// use rubgen::pipeline::run_scenario::scenario_sample;
///
/// let recipes = built_in();
/// let fixtures = recipes.get("fixtures").unwrap();
/// let s = scenario_sample(fixtures, 0).unwrap();
/// let fs_hz = s.measurement.sample_rate_hz;
/// println!(
///     "{} at {:.1} Hz: {} samples of each disk probe at {fs_hz} Hz",
///     s.truth.regime.as_str(),
///     s.params.speed_hz,
///     s.signals.disk_a_m.len()
/// );
/// assert_eq!(s.signals.disk_a_m.len(), s.signals.disk_b_m.len());
/// // The same (recipe, index) always gives the same signals.
/// assert_eq!(scenario_sample(fixtures, 0).unwrap().signals.disk_a_m, s.signals.disk_a_m);
/// ```
pub fn scenario_sample(recipe: &Recipe, index: u64) -> Result<ScenarioSample, String> {
    let ctx = RunContext::new(recipe);
    let split = split_of(recipe, index);
    let group = group_of(index, recipe.balance.group_slots(), recipe.scenarios);
    let selection = select_group(&ctx, group.clone(), &simulate, |c, _| c)
        .into_iter()
        .nth((index - group.start) as usize)
        .expect("a slot's group holds it");
    let Some(c) = selection.kept else {
        let reasons: Vec<String> = selection
            .failures
            .iter()
            .map(|f| f.reason.clone())
            .collect();
        return Err(format!("every candidate failed: {}", reasons.join("; ")));
    };
    let (signals, measurement, _) = recording(&ctx, &c, split).map_err(|f| f.reason.clone())?;
    Ok(ScenarioSample {
        truth: c.run.truth.clone(),
        params: c.params,
        split,
        measurement,
        signals,
    })
}

fn rows_of(
    ctx: &RunContext,
    c: &Candidate,
    split: Split,
    ex: &mut FeatureExtractor,
) -> Result<(Vec<Row>, Vec<Row>), Box<Failure>> {
    let (p, h, e) = (&c.params, &c.run.history, &ctx.extent);
    let (rec, used, start) = recording(ctx, c, split)?;
    let plan = ctx.recipe.output_plan();
    let windows = window_ranges(
        rec.disk_a_m.len(),
        plan.window_samples,
        ctx.recipe.output.windows_per_scenario,
    )
    .ok_or_else(|| {
        Box::new(failure(
            p,
            split,
            "short_record",
            format!(
                "{} recorded samples do not hold {} windows of {}",
                rec.disk_a_m.len(),
                ctx.recipe.output.windows_per_scenario,
                plan.window_samples
            ),
        ))
    })?;
    let fs = used.sample_rate_hz;
    let f = e.decimation_factor;
    let sim0 = start + e.margin_samples;
    let unit = casing_unit(used.casing_quantity);
    let mut rows = Vec::with_capacity(windows.len());
    let mut waveform_rows = Vec::new();
    for (k, w) in windows.iter().enumerate() {
        let sim = sim0 + w.start * f..sim0 + w.end * f;
        let truth = window_truth(h, sim.clone(), p.speed_hz, p.unbalance_kgm);
        let pulses: Vec<f64> = rec
            .keyphasor
            .iter()
            .filter(|&&i| w.contains(&i))
            .map(|&i| (i - w.start) as f64)
            .collect();
        let r = reference(&pulses, p.speed_hz);
        let angle_reference = match r {
            features::AngleReference::Keyphasor { .. } => "keyphasor",
            features::AngleReference::Speed { .. } => "speed",
        };
        let mut feats = disk_features(
            ex,
            &rec.disk_a_m[w.clone()],
            &rec.disk_b_m[w.clone()],
            fs,
            r,
        );
        let mut casing = Vec::new();
        for &node in &c.measurement.casing_nodes {
            let signal = used
                .casing_nodes
                .iter()
                .position(|&n| n == node)
                .map(|j| &rec.casing[j][w.clone()]);
            feats.extend(casing_features(ex, node, unit, signal, fs, r));
            casing.push((node, signal));
        }
        for (b, signal) in rec.housing.iter().enumerate() {
            feats.extend(housing_features(ex, b + 1, &signal[w.clone()], fs, r));
        }
        if ctx.waveforms {
            let signals = WindowSignals {
                disk_a_m: &rec.disk_a_m[w.clone()],
                disk_b_m: &rec.disk_b_m[w.clone()],
                casing,
                keyphasor: pulses.iter().map(|&x| x as i32).collect(),
            };
            waveform_rows.push(waveform_row(ctx.recipe, p, split, k, &signals));
        }
        rows.push(feature_row(&WindowRecord {
            params: p,
            measurement: &c.measurement,
            split,
            window_idx: k,
            window_start_s: h.time_s[sim.start],
            truth: &truth,
            scenario_truth: &c.run.truth,
            steady_state_reached: c.run.steady_state_reached,
            angle_reference,
            clipped_samples: rec.clipped_samples,
            linear_orbit_gap_ratio: c.severity,
            source_slot: c.source_slot,
            features: feats,
        }));
    }
    Ok((rows, waveform_rows))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::failures::{failure_row, failures_schema};
    use generators::RecipeBook;

    fn rigid_ring_recipe() -> Recipe {
        let text =
            "[recipes.x]\ndescription = \"x\"\nscenarios = 2\nseed = 3\nmodel = \"rigid-ring\"\n";
        RecipeBook::from_toml_str(text, "test")
            .and_then(|b| b.get("x").cloned())
            .expect("valid recipe")
    }

    fn panicking_solver(_: &RubScenario) -> Result<RubRun, RubError> {
        panic!("boom at step 17")
    }

    /// The guarded path is the one `run_group` (and so `generate`) takes:
    /// a solver that panics leaves a failure record, the slot returns.
    #[test]
    fn a_candidate_that_panics_is_recorded_as_a_failure() {
        let recipe = rigid_ring_recipe();
        let ctx = RunContext::new(&recipe);
        let mut ex = FeatureExtractor::new();
        let r = run_group_with(&ctx, 1..2, &mut ex, &panicking_solver).remove(0);
        assert!(r.rows.is_empty() && r.waveform_rows.is_empty());
        assert_eq!((r.candidates, r.regime, r.target_met), (1, None, None));
        assert_eq!(r.failures.len(), 1);
        let f = &r.failures[0];
        assert_eq!((f.scenario_id, f.attempt), (1, 0));
        assert_eq!(f.kind, "solver_error");
        assert_eq!(
            f.reason,
            "solver panicked (a bug, please report it): boom at step 17"
        );
        assert_eq!(f.split, r.split.as_str());
        // It fits the failures table like any failure.
        let batch = failures_schema().batch(&[failure_row(f)]).unwrap();
        assert_eq!(batch.num_rows(), 1);
    }

    #[test]
    fn a_solver_error_keeps_its_own_kind() {
        let scenario_error = |_: &RubScenario| -> Result<RubRun, RubError> {
            Err(RubError::NonFinite { time_s: 0.5 })
        };
        let recipe = rigid_ring_recipe();
        let ctx = RunContext::new(&recipe);
        let r = run_group_with(&ctx, 0..1, &mut FeatureExtractor::new(), &scenario_error).remove(0);
        assert_eq!(r.failures[0].kind, "non_finite");
    }
}
