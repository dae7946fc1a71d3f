//! Severity screening under rejection balancing (docs/dataset.md, "Class
//! balance"): a slot aiming at a class with a severity band only
//! simulates draws whose linear orbit-to-gap ratio ρ lies in the band, and
//! every row records ρ. Checked on the rows of a small rigid-ring dataset
//! against the bands of `tests/data/generate_small.toml` (`screened`), with
//! ρ recomputed independently from the row's own parameters through the
//! frequency-domain unbalance response.

use crate::common_generate;

use common_generate::{decoded, generate_ok, scratch, small_recipes, split_files};
use rubgen::model::rotor::Rotor;
use rubgen::solve::harmonic::{Unbalance, unbalance_response};

fn float(cell: &str) -> f64 {
    f64::from_bits(u64::from_str_radix(cell, 16).expect("a float cell"))
}

#[test]
fn screened_slots_simulate_only_draws_inside_their_severity_band() {
    let dir = scratch("balance-screened");
    let out = dir.join("ds");
    generate_ok(&small_recipes(), "screened", &out);
    let files: Vec<_> = ["train", "validation", "test"]
        .iter()
        .flat_map(|s| split_files(&out, s))
        .collect();
    let (names, rows) = decoded(&files);
    let col = |n: &str| {
        names
            .iter()
            .position(|c| c == n)
            .unwrap_or_else(|| panic!("{n}"))
    };
    let (target, rho) = (col("balance_target"), col("linear_orbit_gap_ratio"));
    let (speed, unbalance, clearance) = (col("speed_hz"), col("unbalance_kgm"), col("clearance_m"));
    // One row per kept slot (a slot whose candidates all breached the
    // casing is recorded as a failure instead); both targets must show.
    for t in ["no_rub", "partial_rub"] {
        assert!(rows.iter().any(|r| r[target] == t), "no {t} slot kept");
    }
    let rotor = Rotor::default_machine();
    let disk = rotor.disks[0].node;
    for row in &rows {
        let r = float(&row[rho]);
        let band = match row[target].as_str() {
            "no_rub" => [0.0, 0.9],
            "partial_rub" => [0.95, 1.3],
            other => panic!("unexpected target {other}"),
        };
        assert!(r >= band[0] && r < band[1], "{}: rho {r}", row[target]);
        // ρ from the row's parameters: concentric default rotor, so the
        // gap is the clearance.
        let u = Unbalance {
            node: disk,
            magnitude_kgm: float(&row[unbalance]),
            phase_rad: 0.0,
        };
        let orbit = unbalance_response(&rotor, &u, disk, &[float(&row[speed])]).unwrap()[0];
        let expected = orbit.major_semi_axis_m / float(&row[clearance]);
        assert!(
            (r - expected).abs() <= 1e-9 * expected,
            "rho {r} vs {expected}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Two-sample Kolmogorov–Smirnov statistic D and its asymptotic p-value
/// (Kolmogorov's distribution with Stephens' small-sample correction,
/// λ = (√nₑ + 0.12 + 0.11/√nₑ)·D, nₑ = n·m/(n+m); Press et al., Numerical
/// Recipes, 3rd ed., §14.3.3).
fn ks_two_sample(a: &[f64], b: &[f64]) -> (f64, f64) {
    let sorted = |v: &[f64]| {
        let mut v = v.to_vec();
        v.sort_by(f64::total_cmp);
        v
    };
    let (a, b) = (sorted(a), sorted(b));
    let (n, m) = (a.len() as f64, b.len() as f64);
    let (mut i, mut j, mut d) = (0, 0, 0.0f64);
    while i < a.len() && j < b.len() {
        let x = a[i].min(b[j]);
        while i < a.len() && a[i] <= x {
            i += 1;
        }
        while j < b.len() && b[j] <= x {
            j += 1;
        }
        d = d.max((i as f64 / n - j as f64 / m).abs());
    }
    let ne = n * m / (n + m);
    let lambda = (ne.sqrt() + 0.12 + 0.11 / ne.sqrt()) * d;
    if lambda < 0.2 {
        // Q(λ) > 1 − 1e-20 here, and the series converges too slowly.
        return (d, 1.0);
    }
    let p: f64 = (1..=100)
        .map(|k| {
            let k = f64::from(k);
            2.0 * (-1f64).powf(k - 1.0) * (-2.0 * k * k * lambda * lambda).exp()
        })
        .sum();
    (d, p.clamp(0.0, 1.0))
}

/// The rows of a dataset's kept candidates that hit their slot's target,
/// by class: each parameter column's values.
fn hits_by_class(dir: &std::path::Path, params: &[&str]) -> Vec<(String, Vec<Vec<f64>>)> {
    let files: Vec<_> = ["train", "validation", "test"]
        .iter()
        .flat_map(|s| split_files(dir, s))
        .collect();
    let (names, rows) = decoded(&files);
    let col = |n: &str| names.iter().position(|c| c == n).expect(n);
    let (target, regime) = (col("balance_target"), col("scenario_regime"));
    ["partial_rub", "rub_dominated"]
        .iter()
        .map(|class| {
            let hits: Vec<&Vec<String>> = rows
                .iter()
                .filter(|r| r[target] == *class && r[regime] == *class)
                .collect();
            let values = params
                .iter()
                .map(|p| hits.iter().map(|r| float(&r[col(p)])).collect())
                .collect();
            (class.to_string(), values)
        })
        .collect()
}

/// Item 1 of keeping every candidate that can be kept: a miss that fills
/// another slot of its group must leave each class with the parameter
/// distributions rejection gives. `keep-any` and `per-slot`
/// (`tests/data/generate_small.toml`) ask for the same 240 slots, partial
/// and rub-dominated screened by one severity band as in train-10k, with
/// `keep_any` on and off and different seeds, so the two samples are
/// independent. For each class and each sampled parameter (and ρ), a
/// two-sample Kolmogorov–Smirnov test must not reject equality at a
/// family-wise significance of 1 % (Bonferroni over the 14 tests). The
/// same test does tell the two classes apart by speed (p < 1e-10), so it
/// has the power to see a conditional shift of that kind; and the keep-any
/// run must keep misses for other slots (else the comparison is empty) at
/// fewer candidates.
#[test]
fn kept_misses_leave_each_class_with_the_distributions_of_per_slot_rejection() {
    let dir = scratch("balance-keep-any");
    let (pooled, per_slot) = (dir.join("keep-any"), dir.join("per-slot"));
    generate_ok(&small_recipes(), "keep-any", &pooled);
    generate_ok(&small_recipes(), "per-slot", &per_slot);
    let params = [
        "speed_hz",
        "unbalance_kgm",
        "clearance_m",
        "friction_coefficient",
        "contact_stiffness_n_per_m",
        "rotor_beta_s",
        "linear_orbit_gap_ratio",
    ];
    let (a, b) = (
        hits_by_class(&pooled, &params),
        hits_by_class(&per_slot, &params),
    );
    let alpha = 0.01 / (2 * params.len()) as f64;
    for ((class, va), (_, vb)) in a.iter().zip(&b) {
        for (p, (x, y)) in params.iter().zip(va.iter().zip(vb)) {
            assert!(
                x.len() >= 60 && y.len() >= 60,
                "{class}: {} and {} hits",
                x.len(),
                y.len()
            );
            let (d, pv) = ks_two_sample(x, y);
            assert!(
                pv > alpha,
                "{class} {p}: D = {d:.3}, p = {pv:.2e} (n = {}, {})",
                x.len(),
                y.len()
            );
        }
    }
    let (_, p_speed) = ks_two_sample(&a[0].1[0], &a[1].1[0]);
    assert!(p_speed < 1e-10, "classes by speed: p = {p_speed:.2e}");
    let manifest = |d: &std::path::Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(d.join("manifest.json")).unwrap()).unwrap()
    };
    let (ma, mb) = (manifest(&pooled), manifest(&per_slot));
    let candidates = |m: &serde_json::Value| m["counts"]["candidates"].as_u64().unwrap();
    assert!(
        candidates(&ma) < candidates(&mb),
        "keep-any {} candidates, per-slot {}",
        candidates(&ma),
        candidates(&mb)
    );
    let (names, rows) = decoded(&split_files(&pooled, "train"));
    let (id, source) = (
        names.iter().position(|c| c == "scenario_id").unwrap(),
        names.iter().position(|c| c == "source_slot").unwrap(),
    );
    assert!(
        rows.iter().any(|r| r[id] != r[source]),
        "no miss kept for another slot"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
