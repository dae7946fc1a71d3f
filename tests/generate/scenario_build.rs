//! The pipeline's mapping from sampled parameters to the solver scenario
//! (the two crates' defaults agree: tests/generate/defaults_agree.rs).

use generators::{RecipeBook, Sampler, defaults as g};
use rubgen::model::casing::CasingParams;
use rubgen::model::rotor::Rotor;
use rubgen::pipeline::scenario_build::{SimExtent, rub_scenario};
use rubgen::solve::rub::Stator;

fn recipe(model: &str) -> generators::Recipe {
    let text = format!(
        "[recipes.d]\ndescription = \"defaults\"\nscenarios = 2\nseed = 3\nmodel = \"{model}\"\n"
    );
    RecipeBook::from_toml_str(&text, "inline.toml")
        .unwrap()
        .get("d")
        .unwrap()
        .clone()
}

/// With every parameter at its default, the flexible scenario is the paper
/// rotor in the default casing (the mapping adds nothing of its own), it
/// validates, and its analysis window holds the record and both filter
/// margins.
#[test]
fn default_parameters_give_the_default_machine() {
    let r = recipe("flexible");
    let extent = SimExtent::of(&r.output_plan());
    let p = Sampler::new(&r).sample(0);
    let sc = rub_scenario(&p, &r, &extent);
    sc.validate().unwrap();
    assert_eq!(sc.rotor, Rotor::default_machine());
    let Stator::FlexibleCasing(c) = &sc.stator else {
        panic!("flexible expected")
    };
    assert_eq!(c.params, CasingParams::default());
    assert_eq!(c.contact_stiffness_n_per_m, g::CONTACT_STIFFNESS_N_PER_M);
    assert_eq!(c.probe_node, r.sensors.casing_nodes[0]);
    let window_s = sc.integration.analysis_revolutions as f64 / sc.speed_hz;
    assert!(window_s >= extent.needed_samples() as f64 * r.simulation.dt_s);
    assert_eq!(sc.integration.min_settle_s, r.simulation.settle_s);
    assert_eq!(sc.integration.max_duration_s, r.simulation.max_duration_s);
    assert_eq!(sc.breach_penetration_m, p.clearance_m);
}

/// The rigid ring takes the clearance, eccentricity and friction sampled,
/// and the contact stiffness as its support stiffness.
#[test]
fn rigid_ring_takes_the_sampled_contact() {
    let r = recipe("rigid-ring");
    let extent = SimExtent::of(&r.output_plan());
    let p = Sampler::new(&r).sample(1);
    let sc = rub_scenario(&p, &r, &extent);
    sc.validate().unwrap();
    let Stator::RigidRing(ring) = &sc.stator else {
        panic!("rigid ring expected")
    };
    assert_eq!(ring.clearance_m, p.clearance_m);
    assert_eq!(ring.stiffness_n_per_m, p.contact_stiffness_n_per_m);
    assert_eq!(ring.friction.coefficient, p.friction_coefficient);
    assert_eq!(ring.geometry.eccentricity_m, p.eccentricity_m);
}

/// The clearance belongs to the rotor, the bore to the casing family: a
/// flexible scenario's casing has the sampled bore whatever the clearance,
/// and the disk rim is the bore less the clearance, so the gap the solver
/// sees is the sampled one. Two scenarios that differ only in clearance
/// therefore share one reduced casing (the cache hands out the same model),
/// which is what keeps the generator from reducing a casing per candidate.
#[test]
fn the_clearance_moves_the_disk_rim_not_the_casing_bore() {
    let text = "[recipes.d]\ndescription = \"clearances\"\nscenarios = 2\nseed = 3\nmodel = \"flexible\"\n\
                [recipes.d.contact]\nclearance_m = { dist = \"uniform\", min = 0.006, max = 0.014 }\n";
    let r = RecipeBook::from_toml_str(text, "inline.toml")
        .unwrap()
        .get("d")
        .unwrap()
        .clone();
    let extent = SimExtent::of(&r.output_plan());
    let sampler = Sampler::new(&r);
    let (a, b) = (sampler.sample(0), sampler.sample(1));
    assert_ne!(a.clearance_m, b.clearance_m);
    let mut reduced = Vec::new();
    for p in [&a, &b] {
        let sc = rub_scenario(p, &r, &extent);
        sc.validate().unwrap();
        let Stator::FlexibleCasing(c) = &sc.stator else {
            panic!("flexible expected")
        };
        assert_eq!(c.params.inner_radius_m, g::CASING_INNER_RADIUS_M);
        let rim_m = sc.rotor.disks[0].radius_m;
        assert!((c.params.inner_radius_m - rim_m - p.clearance_m).abs() < 1e-15);
        reduced.push(rubgen::model::casing::reduced_casing(&c.params).unwrap());
    }
    assert!(std::sync::Arc::ptr_eq(&reduced[0], &reduced[1]));
}

/// The housing accelerometers of a recipe on pedestals on a frame read the
/// pedestals' horizontal acceleration: out of contact and without noise,
/// each channel's 1X amplitude is Ω² times the pedestal's x amplitude of
/// the harmonic solution of the mounted rotor, within 1 % (the record's
/// anti-alias filter passes 1X flat to far better; the rest is the
/// least-squares fit over a non-integer number of revolutions). On rigid
/// ground the same channels read their noise floor alone.
#[test]
fn housing_accelerometers_read_the_pedestals_acceleration() {
    use rubgen::pipeline::run_scenario::scenario_sample;
    use rubgen::solve::Unbalance;
    use rubgen::solve::harmonic::unbalance_response_dofs;
    let text = |mounting: &str| {
        format!(
            "[recipes.h]\ndescription = \"housings\"\nscenarios = 1\nseed = 5\nmodel = \"rigid-ring\"\n\
             [recipes.h.operation]\nspeed_hz = 50.0\nunbalance_kgm = 0.01\nunbalance_phase_rad = 0.0\n\
             [recipes.h.contact]\nclearance_m = 0.05\n\
             [recipes.h.foundation]\nmounting = \"{mounting}\"\n\
             [recipes.h.sensors]\nhousing_accelerometers = true\nkeyphasor = false\n\
             [recipes.h.noise.housing]\nfloor_rms_m_per_s2 = {}\n",
            if mounting == "rigid-ground" {
                "0.005"
            } else {
                "0.0"
            }
        )
    };
    let on_frame = RecipeBook::from_toml_str(&text("pedestals-on-frame"), "h.toml").unwrap();
    let r = on_frame.get("h").unwrap();
    let s = scenario_sample(r, 0).unwrap();
    assert_eq!(s.truth.max_nodes_in_contact, 0, "contact-free");
    assert_eq!(s.signals.housing.len(), 2);
    let fs = s.measurement.sample_rate_hz;
    let w = std::f64::consts::TAU * 50.0;
    // Least-squares 1X amplitude (the record need not hold whole periods).
    let one_x = |x: &[f64]| {
        let (mut cc, mut ss, mut cs, mut xc, mut xs) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (i, v) in x.iter().enumerate() {
            let (sn, c) = (w * i as f64 / fs).sin_cos();
            cc += c * c;
            ss += sn * sn;
            cs += c * sn;
            xc += v * c;
            xs += v * sn;
        }
        let det = cc * ss - cs * cs;
        let (a, b) = ((xc * ss - xs * cs) / det, (xs * cc - xc * cs) / det);
        a.hypot(b)
    };
    let sc = rub_scenario(&s.params, r, &SimExtent::of(&r.output_plan()));
    let rotor = sc.mounted_rotor();
    let u = Unbalance {
        node: 0,
        magnitude_kgm: 0.01,
        phase_rad: 0.0,
    };
    let q = unbalance_response_dofs(&rotor, &rotor.matrices(), &u, 50.0).unwrap();
    for (b, signal) in s.signals.housing.iter().enumerate() {
        let exact = w * w * q[rotor.pedestal_x_dof(b)].norm();
        let measured = one_x(signal);
        eprintln!("housing {}: 1X {measured:.5e} vs {exact:.5e} m/s2", b + 1);
        assert!((measured - exact).abs() < 1e-2 * exact, "housing {}", b + 1);
    }
    let ground = RecipeBook::from_toml_str(&text("rigid-ground"), "h.toml").unwrap();
    let s = scenario_sample(ground.get("h").unwrap(), 0).unwrap();
    for signal in &s.signals.housing {
        let rms = (signal.iter().map(|v| v * v).sum::<f64>() / signal.len() as f64).sqrt();
        assert!((rms / 0.005 - 1.0).abs() < 0.1, "floor alone: rms {rms}");
    }
}
