//! The generator crate cannot depend on the solver crate (the
//! workspace keeps recipes free of the physics: README, "Layout"), so the few defaults and labels both state are checked here to
//! be the same numbers and names.

use rubgen::model::casing::CasingParams;
use rubgen::model::rotor::default_rotor as rotor;
use rubgen::solve::rub::{Regime, defaults};

#[test]
fn regime_classes_are_the_solver_labels_in_code_order() {
    let solver: Vec<&str> = Regime::ALL.iter().map(|r| r.as_str()).collect();
    assert_eq!(solver, generators::defaults::REGIME_CLASSES.to_vec());
    for (i, r) in Regime::ALL.iter().enumerate() {
        assert_eq!(r.code(), i as i64);
    }
}

#[test]
fn scenario_defaults_agree() {
    use generators::defaults as g;
    assert_eq!(g::UNBALANCE_KGM, defaults::UNBALANCE_KGM);
    assert_eq!(g::FRICTION_COEFFICIENT, defaults::FRICTION_COEFFICIENT);
    assert_eq!(
        g::CONTACT_STIFFNESS_N_PER_M,
        defaults::CONTACT_STIFFNESS_N_PER_M
    );
    assert_eq!(g::CLEARANCE_M, defaults::CLEARANCE_M);
    assert_eq!(g::DISK_MASS_KG, rotor::DISK_MASS_KG);
    assert_eq!(
        g::DISK_DIAMETRAL_INERTIA_KGM2,
        rotor::DISK_DIAMETRAL_INERTIA_KGM2
    );
    assert_eq!(g::DISK_POLAR_INERTIA_KGM2, rotor::DISK_POLAR_INERTIA_KGM2);
    assert_eq!(
        g::BEARING_STIFFNESS_N_PER_M,
        rotor::BEARING_STIFFNESS_N_PER_M
    );
    assert_eq!(g::BEARING_DAMPING_NS_PER_M, rotor::BEARING_DAMPING_NS_PER_M);
    use rubgen::model::rotor::structural_damping as sd;
    let machine = rubgen::model::rotor::Rotor::default_machine().structural_damping;
    assert_eq!(g::ROTOR_ALPHA_PER_S, machine.alpha_per_s);
    assert_eq!(g::ROTOR_BETA_S, machine.beta_s);
    assert_eq!(g::ROTOR_BETA_S, rotor::DEFAULT_MACHINE_BETA_S);
    assert_eq!(machine.modal_ratio, 0.0);
    assert_eq!(g::MAX_ROTOR_ALPHA_PER_S, sd::MAX_ALPHA_PER_S);
    assert_eq!(g::MAX_ROTOR_BETA_S, sd::MAX_BETA_S);
    let casing = CasingParams::default();
    assert_eq!(g::CASING_THICKNESS_M, casing.thickness_m);
    assert_eq!(g::CASING_LENGTH_M, casing.length_m);
    assert_eq!(
        g::CASING_CIRCUMFERENTIAL_ELEMENTS,
        casing.circumferential_elements
    );
    assert_eq!(g::DT_S, rubgen::solve::rub::DEFAULT_DT_S);
    // The paper's clearance: casing inner radius minus the disk rim radius.
    assert!((casing.inner_radius_m - rotor::DISK_RADIUS_M - g::CLEARANCE_M).abs() < 1e-12);
}

/// The longest simulated duration: one bound for recipes and the solver. A
/// recipe asking for just over it is refused, and the solver accepts a
/// scenario at it and refuses one just over it.
#[test]
fn the_duration_bound_is_the_same_for_recipes_and_solver() {
    use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
    use rubgen::model::rotor::Rotor;
    use rubgen::solve::rub::{Integration, MAX_DURATION_S, RubScenario, Stator};
    let over = MAX_DURATION_S * (1.0 + 1e-9);
    let recipe = |max_s: f64| {
        let text = format!(
            "[recipes.r]\ndescription = \"d\"\nscenarios = 1\nseed = 1\n[recipes.r.simulation]\nmax_duration_s = {max_s:?}\n"
        );
        generators::RecipeBook::from_toml_str(&text, "bound.toml")
    };
    let refused = recipe(over).expect_err("a recipe beyond the bound is refused");
    assert!(
        refused.to_string().contains("simulation.max_duration_s"),
        "{refused}"
    );
    let ring = Stator::RigidRing(RigidRing {
        stiffness_n_per_m: 1e7,
        clearance_m: defaults::CLEARANCE_M,
        friction: Friction::coulomb(0.1),
        geometry: ClearanceGeometry::concentric(),
    });
    let scenario = |max_s: f64| {
        RubScenario::builder(Rotor::paper_default(), ring.clone(), 50.0)
            .integration(Integration::up_to(max_s))
            .build()
    };
    assert!(scenario(MAX_DURATION_S).validate().is_ok());
    assert!(scenario(over).validate().is_err());
}
