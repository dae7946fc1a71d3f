//! The shipped `datasets.toml`, and every bad-input case: refused before any
//! work, with a message naming the file, the recipe, the key, the value and
//! the allowed range.

use generators::{Balance, Distribution, Model, RecipeBook, RecipeError, Sampler, Sampling};
use std::path::Path;

fn shipped() -> RecipeBook {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../datasets.toml");
    RecipeBook::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn every_shipped_recipe_parses_and_validates() {
    let book = shipped();
    let names: Vec<&str> = book.names().collect();
    assert_eq!(
        names,
        [
            "fixtures",
            "paper-concentric",
            "paper-eccentric",
            "quickstart",
            "train-10k"
        ]
    );
    for (name, description) in book.list() {
        assert!(
            !description.is_empty() && !description.contains('\n'),
            "{name}"
        );
        assert!(book.source(name).is_some_and(|s| s.contains("description")));
    }
}

#[test]
fn shipped_recipes_have_the_intended_shape() {
    let book = shipped();
    let quick = book.get("quickstart").unwrap();
    assert!((200..=500).contains(&quick.scenarios));
    // LHS over a 0.8/0.2 choice: exactly 80 % rigid ring.
    let sampler = Sampler::new(quick);
    let rigid = (0..quick.scenarios)
        .filter(|&i| sampler.sample(i).model == Model::RigidRing)
        .count();
    assert_eq!(rigid as u64, quick.scenarios * 4 / 5);

    // Paper sweeps: every integer speed 40..=110 Hz exactly once.
    for name in ["paper-concentric", "paper-eccentric"] {
        let r = book.get(name).unwrap();
        assert_eq!(r.sampling, Sampling::LatinHypercube);
        let s = Sampler::new(r);
        let mut speeds: Vec<f64> = (0..r.scenarios).map(|i| s.sample(i).speed_hz).collect();
        speeds.sort_by(f64::total_cmp);
        let want: Vec<f64> = (40..=110).map(f64::from).collect();
        assert_eq!(speeds, want, "{name}");
        let p = s.sample(0);
        assert_eq!(p.model, Model::Flexible);
        assert_eq!(
            (
                p.clearance_m,
                p.friction_coefficient,
                p.contact_stiffness_n_per_m
            ),
            (0.010, generators::defaults::FRICTION_COEFFICIENT, 1e7)
        );
        assert_eq!(
            p.eccentricity_m,
            if name == "paper-eccentric" {
                0.005
            } else {
                0.0
            }
        );
    }

    let train = book.get("train-10k").unwrap();
    assert_eq!(train.scenarios, 10_000);
    assert!(matches!(train.balance, Balance::Rejection { .. }));
    assert_eq!(book.get("fixtures").unwrap().scenarios, 8);
}

#[test]
fn the_resolved_recipe_round_trips_through_toml() {
    let book = shipped();
    for name in book.names() {
        let r = book.get(name).unwrap();
        let text = r.to_toml_string().unwrap();
        let back = generators::Recipe::from_toml_str(&text)
            .unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
        // The merged class proposals are derived at load time, not TOML.
        let mut expected = r.clone();
        expected.proposal_recipes.clear();
        assert_eq!(back, expected, "{name}");
    }
}

const BASE: &str = r#"
[recipes.r]
description = "base"
scenarios = 10
seed = 1
[recipes.r.operation]
speed_hz = { dist = "uniform", min = 40.0, max = 110.0 }
"#;

/// Loads BASE with `edit` applied; the recipe must be refused, and the
/// message must hold every one of `needles` plus the file and recipe names.
fn refused(edit: impl Fn(&str) -> String, needles: &[&str]) -> RecipeError {
    let text = edit(BASE);
    let err = RecipeBook::from_toml_str(&text, "bad.toml").expect_err(&text);
    let msg = err.to_string();
    assert!(msg.contains("bad.toml"), "no file in: {msg}");
    assert!(
        msg.contains("`r`")
            || matches!(
                err,
                RecipeError::Syntax { .. } | RecipeError::TopLevel { .. }
            ),
        "no recipe in: {msg}"
    );
    for n in needles {
        assert!(msg.contains(n), "`{n}` missing from: {msg}");
    }
    err
}

/// Appends tables (or keys of a table opened by `extra`) at the end.
fn append(extra: &'static str) -> impl Fn(&str) -> String {
    move |base: &str| format!("{base}{extra}\n")
}

/// Adds top-level recipe keys (before the first sub-table).
fn top(extra: &'static str) -> impl Fn(&str) -> String {
    move |base: &str| base.replace("seed = 1\n", &format!("seed = 1\n{extra}\n"))
}

#[test]
fn the_base_recipe_is_accepted() {
    RecipeBook::from_toml_str(BASE, "bad.toml").unwrap();
}

#[test]
fn unknown_keys_are_refused_with_their_path_and_the_allowed_keys() {
    let e = refused(
        append("[recipes.r.rotor]\ndisk_mas_kg = 38.5"),
        &["rotor.disk_mas_kg", "38.5", "disk_mass_kg"],
    );
    assert!(matches!(e, RecipeError::Schema { .. }));
    refused(
        |b| b.replace("seed = 1", "seed = 1\nsamples = 3"),
        &["samples", "3", "scenarios"],
    );
    refused(
        |b| b.replace("max = 110.0 }", "max = 110.0, mode = 70.0 }"),
        &["operation.speed_hz", "mode", "70"],
    );
    refused(
        |b| b.replace("\"uniform\"", "\"gaussian\""),
        &["operation.speed_hz", "gaussian", "truncated-normal"],
    );
    refused(|b| format!("{b}\n[recipe.typo]\nx = 1\n"), &["recipe"]);
}

#[test]
fn wrong_types_and_missing_keys_are_refused() {
    refused(
        |b| b.replace("scenarios = 10", "scenarios = \"ten\""),
        &["scenarios", "ten"],
    );
    refused(
        |b| b.replace("scenarios = 10", "scenarios = -5"),
        &["scenarios", "-5"],
    );
    refused(
        |b| b.replace("description = \"base\"\n", ""),
        &["description", "(missing)"],
    );
    refused(top("model = \"rigid\""), &["model", "rigid", "rigid-ring"]);
}

#[test]
fn reversed_ranges_and_non_finite_values_are_refused() {
    refused(
        |b| b.replace("min = 40.0, max = 110.0", "min = 110.0, max = 40.0"),
        &["operation.speed_hz", "min = 110.0", "min ≤ max", "reversed"],
    );
    refused(
        |b| b.replace("min = 40.0, max = 110.0", "min = nan, max = 110.0"),
        &["operation.speed_hz", "nan", "finite"],
    );
    refused(
        append("[recipes.r.contact]\nfriction_coefficient = inf"),
        &["contact.friction_coefficient", "inf", "finite"],
    );
    refused(
        append(
            "[recipes.r.contact]\nfriction_coefficient = { dist = \"truncated-normal\", mean = 0.1, std = 0.0, min = 0.0, max = 0.2 }",
        ),
        &["contact.friction_coefficient", "std", "std > 0"],
    );
    refused(
        append("[recipes.r.operation.unbalance_kgm]\ndist = \"log-uniform\"\nmin = 0.0\nmax = 0.1"),
        &["operation.unbalance_kgm", "min = 0.0", "0 < min"],
    );
}

#[test]
fn non_physical_clearance_and_eccentricity_are_refused() {
    refused(
        append("[recipes.r.contact]\nclearance_m = -0.01"),
        &["contact.clearance_m", "-0.01", "(0, 0.1]"],
    );
    refused(
        append("[recipes.r.contact]\nclearance_m = 0.0"),
        &["contact.clearance_m", "0.0", "(0, 0.1]"],
    );
    // The rim radius is the bore less the clearance: against the smallest
    // sampled bore.
    refused(
        append(
            "[recipes.r.casing]\ninner_radius_m = { dist = \"choice\", values = [0.1, 0.2] }\n[recipes.r.contact]\nclearance_m = 0.06",
        ),
        &["contact.clearance_m", "0.06", "(0, 0.05]", "rim radius"],
    );
    refused(
        append("[recipes.r.casing]\ninner_radius_m = 0.02"),
        &["casing.inner_radius_m", "0.02", "[0.05, 1]"],
    );
    refused(
        append(
            "[recipes.r.contact]\neccentricity_m = { dist = \"uniform\", min = 0.0, max = 0.012 }",
        ),
        &["contact.eccentricity_m", "max = 0.012", "[0, 0.01)"],
    );
    // Equal to the smallest sampled clearance: the gap closes, refused.
    refused(
        append(
            "[recipes.r.contact]\nclearance_m = { dist = \"uniform\", min = 0.006, max = 0.014 }\neccentricity_m = 0.006",
        ),
        &["contact.eccentricity_m", "0.006", "[0, 0.006)"],
    );
    refused(
        append("[recipes.r.contact]\neccentricity_m = -0.001"),
        &["contact.eccentricity_m", "-0.001", "[0, ∞)"],
    );
}

#[test]
fn non_physical_foundations_are_refused() {
    refused(
        append("[recipes.r.foundation]\nmounting = \"on-springs\""),
        &["mounting", "on-springs"],
    );
    refused(
        append("[recipes.r.foundation]\nframe_freq_hz = -5.0"),
        &["foundation.frame_freq_hz", "-5", "(0, 10000]"],
    );
    refused(
        append("[recipes.r.foundation]\npedestal_mass_kg = 0.0"),
        &["foundation.pedestal_mass_kg", "(0, 100000]"],
    );
    refused(
        append("[recipes.r.foundation]\nframe_damping_ratio = 1.0"),
        &["foundation.frame_damping_ratio", "[0, 1)"],
    );
    refused(
        append("[recipes.r.foundation]\nframe_stiffness_n_per_m = 1e8"),
        &["frame_stiffness_n_per_m"],
    );
    refused(
        append("[recipes.r.foundation]\nambient_force_rms_n = -1.0"),
        &["foundation.ambient_force_rms_n", "-1", "[0, 1000000]"],
    );
    refused(
        append("[recipes.r.foundation]\nambient_band_hz = [500.0, 50.0]"),
        &["foundation.ambient_band_hz[1]", "50", "(500, 10000]"],
    );
    refused(
        append("[recipes.r.foundation]\nambient_band_hz = [0.0, 50.0]"),
        &["foundation.ambient_band_hz[0]", "(0, 10000]"],
    );
}

#[test]
fn bad_counts_and_splits_are_refused() {
    refused(
        |b| b.replace("scenarios = 10", "scenarios = 0"),
        &["scenarios", "0", "1 ..="],
    );
    refused(
        top("splits = { train = 0.8, validation = 0.1, test = 0.2 }"),
        &["splits", "summing to 1", "1.1"],
    );
    refused(
        top("splits = { train = 1.2, validation = -0.1, test = -0.1 }"),
        &["splits.train", "1.2", "[0, 1]"],
    );
}

#[test]
fn probes_outside_the_mesh_are_refused() {
    refused(
        append("[recipes.r.sensors]\ncasing_nodes = [0, 64]"),
        &["sensors.casing_nodes[1]", "64", "0 ..= 63"],
    );
    refused(
        append(
            "[recipes.r.casing]\ncircumferential_elements = 32\n[recipes.r.sensors]\ncasing_nodes = [40]",
        ),
        &["sensors.casing_nodes[0]", "40", "0 ..= 31"],
    );
}

#[test]
fn bad_rates_and_windows_are_refused() {
    // 12.5 x 110 Hz = 1375 Hz is the lowest rate.
    refused(
        append("[recipes.r.output]\nsample_rate_hz = 1000.0"),
        &["output.sample_rate_hz", "1000", "[1375, 10000] Hz", "5X"],
    );
    refused(
        append("[recipes.r.output]\nsample_rate_hz = 3000.0"),
        &["output.sample_rate_hz", "3000", "integer"],
    );
    refused(
        append("[recipes.r.output]\nwindow_s = 2.0"),
        &["output.window_s", "2.0", "record"],
    );
    refused(
        append("[recipes.r.output]\nwindow_s = 0.06"),
        &["output.window_s", "0.06", "≥ 0.1 s", "revolutions"],
    );
    refused(
        append("[recipes.r.output]\nwindow_s = 0.50001"),
        &["output.window_s", "0.50001", "whole number of samples"],
    );
    refused(
        append("[recipes.r.simulation]\nmax_duration_s = 1.5"),
        &[
            "simulation.max_duration_s",
            "1.5",
            "≥ settle_s + record_s = 2",
        ],
    );
    refused(
        append("[recipes.r.simulation]\ndt_s = 0.0005"),
        &["simulation.dt_s", "0.0005", "steps per revolution"],
    );
}

#[test]
fn bad_noise_and_balance_settings_are_refused() {
    refused(
        append("[recipes.r.noise.disk]\nadc = { bits = 16, full_scale_m_per_s2 = 100.0 }"),
        &[
            "noise.disk.adc",
            "full_scale_m_per_s2",
            "`full_scale_m` only",
        ],
    );
    refused(
        append("[recipes.r.noise.casing]\nadc = { bits = 40, full_scale_m_per_s2 = 100.0 }"),
        &["noise.casing.adc.bits", "40", "2 ..= 32"],
    );
    refused(
        append("[recipes.r.noise.speed_fluctuation]\nsinusoid_fraction = 0.5\nsinusoid_hz = 1.0"),
        &[
            "noise.speed_fluctuation.sinusoid_fraction",
            "0.5",
            "[0, 0.1)",
        ],
    );
    refused(
        top("balance = { strategy = \"rejection\", classes = [\"no_rub\", \"whip\"] }"),
        &["balance.classes[1]", "whip", "full_annular_rub"],
    );
    refused(
        top(
            "balance = { strategy = \"stratified-speed-unbalance\", speed_bins = 4, unbalance_bins = 3 }",
        ),
        &["balance.unbalance_bins", "3", "fixed parameter"],
    );
    refused(
        top("balance = { strategy = \"quota\" }"),
        &["balance", "quota", "rejection"],
    );
}

#[test]
fn bad_severity_bands_and_proposals_are_refused() {
    const REJECTION: &str =
        "[recipes.r.balance]\nstrategy = \"rejection\"\nclasses = [\"no_rub\", \"partial_rub\"]\n";
    let with = |extra: &'static str| move |base: &str| format!("{base}{REJECTION}{extra}\n");
    refused(
        with("severity_bands = { rub_dominated = [1.0, 2.0] }"),
        &["balance.severity_bands.rub_dominated", "target classes"],
    );
    refused(
        with("severity_bands = { no_rub = [0.9, 0.1] }"),
        &[
            "balance.severity_bands.no_rub",
            "[0.9, 0.1]",
            "0 <= low < high",
        ],
    );
    refused(
        with("[recipes.r.balance.proposals.full_annular_rub]\noperation = { speed_hz = 50.0 }"),
        &["balance.proposals.full_annular_rub", "target classes"],
    );
    refused(
        with("[recipes.r.balance.proposals.partial_rub]\nsimulation = { settle_s = 2.0 }"),
        &[
            "balance.proposals.partial_rub.simulation",
            "parameter distributions only",
        ],
    );
    // A proposal is validated like a recipe; errors name the key under it.
    refused(
        with(
            "[recipes.r.balance.proposals.partial_rub.operation]\nspeed_hz = { dist = \"uniform\", min = 90.0, max = 50.0 }",
        ),
        &[
            "balance.proposals.partial_rub.operation.speed_hz",
            "reversed range",
        ],
    );
}

#[test]
fn bad_noise_floors_are_refused() {
    refused(
        append("[recipes.r.noise.disk]\nfloor_rms_m = -1e-7"),
        &[
            "noise.disk.floor_rms_m",
            "-0.0000001",
            "[0, ∞) (finite)",
            "RMS",
        ],
    );
    for v in ["nan", "inf"] {
        refused(
            |base: &str| format!("{base}[recipes.r.noise.casing]\nfloor_rms_m_per_s2 = {v}\n"),
            &["noise.casing.floor_rms_m_per_s2", v, "a finite number"],
        );
    }
    refused(
        append(
            "[recipes.r.noise.disk]\nfloor_rms_m = { dist = \"uniform\", min = -1e-6, max = 1e-6 }",
        ),
        &["noise.disk.floor_rms_m", "support [-0.000001, 0.000001]"],
    );
    // The unit follows the channel: the disk probes measure displacement,
    // the default casing sensor acceleration.
    refused(
        append("[recipes.r.noise.disk]\nfloor_rms_m_per_s2 = 0.01"),
        &[
            "noise.disk.floor_rms_m_per_s2",
            "0.01",
            "`floor_rms_m` instead",
        ],
    );
    refused(
        append("[recipes.r.noise.casing]\nfloor_rms_m = 1e-6"),
        &[
            "noise.casing.floor_rms_m",
            "`floor_rms_m_per_s2` instead",
            "Acceleration",
        ],
    );
}

/// A class proposal replaces only the keys it names: the other
/// distributions are the recipe's, and `--scenarios` reaches the proposal
/// too (its Latin-hypercube strata must match the recipe's).
#[test]
fn a_proposal_merges_over_the_recipe_and_follows_overrides() {
    let text = format!(
        "{BASE}[recipes.r.contact]\nfriction_coefficient = 0.03\n[recipes.r.balance]\nstrategy = \"rejection\"\nclasses = [\"no_rub\", \"partial_rub\"]\n[recipes.r.balance.proposals.partial_rub.operation]\nunbalance_kgm = 0.2\n"
    );
    let book = RecipeBook::from_toml_str(&text, "ok.toml").unwrap();
    let r = book.get("r").unwrap();
    let p = &r.proposal_recipes["partial_rub"];
    assert_eq!(p.operation.speed_hz, r.operation.speed_hz);
    assert_eq!(
        p.contact.friction_coefficient,
        r.contact.friction_coefficient
    );
    assert_ne!(p.operation.unbalance_kgm, r.operation.unbalance_kgm);
    let o = r.clone().with_overrides(None, Some(37)).unwrap();
    assert_eq!(o.proposal_recipes["partial_rub"].scenarios, 37);
}

#[test]
fn noise_floors_default_per_quantity_and_are_written_out() {
    use generators::defaults::{ACCELERATION_FLOOR_RMS_M_PER_S2, DISPLACEMENT_FLOOR_RMS_M};
    let book = RecipeBook::from_toml_str(BASE, "bad.toml").unwrap();
    let r = book.get("r").unwrap();
    let text = r.to_toml_string().unwrap();
    assert!(
        text.contains(&format!("floor_rms_m = {DISPLACEMENT_FLOOR_RMS_M:e}"))
            || text.contains(&format!("floor_rms_m = {DISPLACEMENT_FLOOR_RMS_M}")),
        "{text}"
    );
    assert!(text.contains("floor_rms_m_per_s2 = "), "{text}");
    let m = Sampler::new(r).measurement(3, 0);
    assert_eq!(m.disk.floor.unwrap().rms, DISPLACEMENT_FLOOR_RMS_M);
    assert_eq!(m.casing.floor.unwrap().rms, ACCELERATION_FLOOR_RMS_M_PER_S2);
    // A displacement casing sensor takes the displacement default, under
    // its own key; 0 switches a floor off.
    let text = format!(
        "{BASE}[recipes.r.sensors]\ncasing_quantity = \"displacement\"\n\
         [recipes.r.noise.disk]\nfloor_rms_m = 0.0\n"
    );
    let book = RecipeBook::from_toml_str(&text, "ok.toml").unwrap();
    let r = book.get("r").unwrap();
    assert_eq!(
        r.noise.casing.floor_rms_m,
        Some(Distribution::fixed(DISPLACEMENT_FLOOR_RMS_M))
    );
    assert_eq!(r.noise.casing.floor_rms_m_per_s2, None);
    let m = Sampler::new(r).measurement(0, 0);
    assert_eq!(m.disk.floor, None);
    assert_eq!(m.casing.floor.unwrap().rms, DISPLACEMENT_FLOOR_RMS_M);
    // Writing the defaults out again changes nothing.
    let mut again = r.clone();
    again.write_out_defaults();
    assert_eq!(&again, r);
}

#[test]
fn a_floor_distribution_is_sampled_per_scenario() {
    let text = format!(
        "{BASE}[recipes.r.noise.casing]\n\
         floor_rms_m_per_s2 = {{ dist = \"log-uniform\", min = 1e-3, max = 1e-2 }}\n"
    );
    let book = RecipeBook::from_toml_str(&text, "ok.toml").unwrap();
    let s = Sampler::new(book.get("r").unwrap());
    let floors: Vec<f64> = (0..10)
        .map(|i| s.measurement(i, 0).casing.floor.unwrap().rms)
        .collect();
    assert!(
        floors.iter().all(|f| (1e-3..=1e-2).contains(f)),
        "{floors:?}"
    );
    assert!(floors.windows(2).any(|w| w[0] != w[1]), "{floors:?}");
}

#[test]
fn an_unknown_recipe_name_lists_the_available_ones() {
    let book = RecipeBook::from_toml_str(BASE, "bad.toml").unwrap();
    let msg = book.get("quick").unwrap_err().to_string();
    assert!(
        msg.contains("bad.toml") && msg.contains("quick") && msg.contains("available: r"),
        "{msg}"
    );
}

#[test]
fn toml_syntax_errors_name_the_file_and_line() {
    let msg = RecipeBook::from_toml_str("[recipes.r\n", "bad.toml")
        .unwrap_err()
        .to_string();
    assert!(msg.contains("bad.toml") && msg.contains("line 1"), "{msg}");
}

#[test]
fn cli_overrides_are_validated_too() {
    let book = RecipeBook::from_toml_str(BASE, "bad.toml").unwrap();
    let r = book.get("r").unwrap().clone();
    let o = r.clone().with_overrides(Some(99), Some(500)).unwrap();
    assert_eq!((o.seed, o.scenarios), (99, 500));
    let e = r.with_overrides(None, Some(0)).unwrap_err();
    assert_eq!(e.key, "scenarios");
    assert_eq!(e.value, "0");
}
