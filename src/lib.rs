//! # rubgen — labelled, reproducible vibration data of rotor–casing rub
//!
//! rubgen turns a finite-element model of a rubbing rotor inside a flexible
//! casing into labelled vibration datasets for machinery diagnostics. The
//! physics follows Liu, Lu & Feng, "Harmonic Frequency Analysis of
//! Asynchronous Motion in a Rubbing Rotor System with Flexible Casing
//! Constraint", Aerospace 2026, 13, 298; the README's section "The model
//! and its references" and `docs/` are the technical reference.
//!
//! This crate is the model, its solvers and the dataset pipeline; data
//! flows down this list:
//!
//! * [`model`] — the linear structures: the rotor ([`model::rotor`]:
//!   Timoshenko shaft elements with gyroscopic terms, rigid disks, linear
//!   bearings, assembly of M, C, G, K, the paper's default rotor, TOML
//!   descriptions) and the flexible casing ([`model::casing`]: shell
//!   elements, mesh, modal reduction with exact static compliance at the
//!   rub ring);
//! * [`contact`] — the rub-impact laws: the paper's multi-node law on the
//!   casing ring, the rigid ring on an elastic support, Coulomb friction,
//!   concentric or eccentric clearance;
//! * [`solve`] — complex modes of the damped gyroscopic rotor, Campbell
//!   diagrams with mode tracking, critical speeds, the frequency-domain
//!   unbalance response, and the coupled rub simulation ([`solve::rub`]:
//!   a [`solve::rub::RubScenario`] in, a run with its ground truth out);
//! * [`pipeline`] — from runs to the numbers users read: a run's spectral
//!   peaks and summary, and the `generate` driver (recipe → scenarios →
//!   simulate → sensors → features → labelled rows);
//! * [`io`] — Parquet written atomically, and rubgen's tables read back;
//! * [`indicator_bench`] — ROC AUC and best-threshold balanced accuracy of
//!   every indicator of a generated dataset per regime and noise level
//!   (`rubgen bench-indicators`);
//! * [`plot`] — pictures (PNG, SVG) of runs, sweeps and Campbell diagrams.
//!
//! Sibling crates: `rubgen-features` (indicators computed from plain sample
//! arrays, usable on measured data) and `rubgen-generators` (recipes,
//! scenario sampling, sensors and noise).
//!
//! ## Example: the paper's critical speeds
//!
//! ```
//! use rubgen::model::rotor::Rotor;
//! use rubgen::solve::critical_speeds;
//!
//! let rotor = Rotor::paper_default();
//! let c = critical_speeds(&rotor, 200.0, 201).unwrap();
//! // The paper reports 48.1 Hz (disk pitching) and 151.9 Hz (bending).
//! assert!((c.forward[0] - 48.1).abs() < 0.25);
//! assert!((c.forward[1] - 151.9).abs() < 0.76);
//! ```
//!
//! ## Example: linear unbalance response at 70 Hz
//!
//! ```
//! use rubgen::model::rotor::Rotor;
//! use rubgen::solve::{Unbalance, unbalance_response};
//!
//! let rotor = Rotor::paper_default();
//! let u = Unbalance { node: 0, magnitude_kgm: 0.1, phase_rad: 0.0 };
//! let r = unbalance_response(&rotor, &u, 0, &[70.0]).unwrap();
//! // Above the first critical speed the disk whirls forward, circularly.
//! assert!(r[0].backward_amp_m < 1e-9 * r[0].forward_amp_m);
//! println!("disk whirl radius at 70 Hz: {:.2} mm", 1e3 * r[0].forward_amp_m);
//! ```

//!
//! ## Example: one rub scenario
//!
//! A scenario has one constructor, [`solve::rub::RubScenario::builder`],
//! which sets the documented defaults (the rotor's first disk rubs, the
//! default unbalance, the breach bound at the clearance, the default
//! integration); everything else is a builder call.
//!
//! ```
//! use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
//! use rubgen::model::rotor::Rotor;
//! use rubgen::solve::rub::{Integration, Regime, RubScenario, Stator, simulate};
//!
//! let ring = Stator::RigidRing(RigidRing {
//!     stiffness_n_per_m: 1e8,
//!     clearance_m: 0.010,
//!     friction: Friction::coulomb(0.1),
//!     geometry: ClearanceGeometry::concentric(),
//! });
//! let scenario = RubScenario::builder(Rotor::default_machine(), ring, 30.0)
//!     .unbalance_kgm(0.1)
//!     .integration(Integration::up_to(2.0))
//!     .build();
//! let run = simulate(&scenario).unwrap();
//! // Well below the first critical speed (48.1 Hz) the 0.1 kg·m orbit
//! // stays inside the 10 mm clearance: no rub.
//! assert_eq!(run.truth.regime, Regime::NoRub);
//! assert!(run.truth.max_whirl_radius_m < 0.010);
//! ```

/// `assert!` in test and debug builds and with the `invariant-checks`
/// feature (which every `cargo test` turns on, in any profile); nothing in
/// the release build users run. For the solver's internal invariants.
#[macro_export]
macro_rules! invariant {
    ($($arg:tt)+) => {
        if cfg!(any(debug_assertions, feature = "invariant-checks")) {
            assert!($($arg)+);
        }
    };
}

pub mod contact;
pub mod indicator_bench;
pub mod io;
pub mod model;
pub mod pipeline;
pub mod plot;
pub mod solve;
