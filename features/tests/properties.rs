//! Property tests: random finite inputs never panic and give only
//! finite outputs; degenerate inputs get a typed error, never NaN.

use features::{AngleReference, FeatureError, compute_features, feature_names};
use proptest::prelude::*;

/// Finite values spanning ~600 decades: mantissa in (−1, 1) times 10^e.
fn finite_value() -> impl Strategy<Value = f64> {
    (-1.0f64..1.0, -300i32..300).prop_map(|(m, e)| m * 10f64.powi(e))
}

fn assert_all_finite(f: &features::FeatureValues) {
    assert_eq!(f.entries.len(), feature_names().len());
    for (n, v) in &f.entries {
        assert!(v.is_finite(), "{n} = {v}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Arbitrary finite samples, any valid speed: Ok with all-finite values
    /// (or the typed Constant error if the draw happens to be constant).
    #[test]
    fn random_finite_inputs_give_finite_features(
        x in prop::collection::vec(finite_value(), 1500),
        y in prop::collection::vec(finite_value(), 1500),
        speed_hz in 10.0f64..100.0,
    ) {
        match compute_features(&x, &y, 1000.0, AngleReference::Speed { speed_hz }) {
            Ok(f) => assert_all_finite(&f),
            Err(e) => prop_assert!(matches!(e, FeatureError::Constant { .. }), "{e}"),
        }
    }

    /// Random tones plus random noise at random scale (the realistic case):
    /// always Ok and finite.
    #[test]
    fn random_signals_any_scale(
        scale_exp in -200i32..200,
        a in 0.0f64..2.0,
        f_order in 0.05f64..8.0,
        speed_hz in 13.0f64..400.0,
        noise in prop::collection::vec(-1.0f64..1.0, 4000),
    ) {
        let fs = 4000.0;
        let s = 10f64.powi(scale_exp);
        let x: Vec<f64> = noise.iter().enumerate()
            .map(|(i, n)| s * (a * (2.0 * std::f64::consts::PI * f_order * speed_hz * i as f64 / fs).cos() + n))
            .collect();
        let y: Vec<f64> = x.iter().rev().map(|v| 0.5 * v).collect();
        let f = compute_features(&x, &y, fs, AngleReference::Speed { speed_hz }).unwrap();
        assert_all_finite(&f);
    }

    /// Any lengths, any sample rate, any speed (including invalid): either Ok
    /// and finite, or one of the typed errors.
    #[test]
    fn arbitrary_settings_never_panic(
        n in 0usize..3000,
        fs_hz in prop_oneof![Just(f64::NAN), Just(0.0), Just(-5.0), Just(f64::INFINITY), 1.0f64..1e5],
        speed_hz in prop_oneof![Just(f64::NAN), Just(0.0), Just(-1.0), 0.01f64..1e4],
    ) {
        let x: Vec<f64> = (0..n).map(|i| ((i * 7919) % 101) as f64).collect();
        let y: Vec<f64> = (0..n).map(|i| ((i * 104_729) % 97) as f64).collect();
        if let Ok(f) = compute_features(&x, &y, fs_hz, AngleReference::Speed { speed_hz }) {
            assert_all_finite(&f);
        }
    }

    /// Constant channels → Constant error, whatever the value.
    #[test]
    fn constant_is_typed_error(c in finite_value(), n in 16usize..3000) {
        let x = vec![c; n];
        let y: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let r = compute_features(&x, &y, 1000.0, AngleReference::Speed { speed_hz: 50.0 });
        prop_assert!(matches!(r, Err(FeatureError::Constant { .. })), "{r:?}");
    }

    /// A NaN or infinity anywhere → NonFinite error naming its index.
    #[test]
    fn non_finite_is_typed_error(
        idx in 0usize..2000,
        bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
        in_y in any::<bool>(),
    ) {
        let mut x: Vec<f64> = (0..2000).map(|i| (i as f64 * 0.3).sin()).collect();
        let mut y = x.clone();
        if in_y { y[idx] = bad } else { x[idx] = bad }
        let r = compute_features(&x, &y, 1000.0, AngleReference::Speed { speed_hz: 50.0 });
        let ok = matches!(&r, Err(FeatureError::NonFinite { index, .. }) if *index == idx);
        prop_assert!(ok, "{r:?}");
    }

    /// Fewer than 12 whole revolutions → TooFewRevolutions (or TooShort below 16 samples).
    #[test]
    fn too_short_is_typed_error(n in 1usize..240) {
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).sin()).collect();
        let r = compute_features(&x, &x, 1000.0, AngleReference::Speed { speed_hz: 50.0 });
        let ok = matches!(r, Err(FeatureError::TooFewRevolutions { .. } | FeatureError::TooShort { .. } | FeatureError::Constant { .. }));
        prop_assert!(ok, "{r:?}");
    }
}

#[test]
fn zero_length_is_typed_error() {
    let r = compute_features(&[], &[], 1000.0, AngleReference::Speed { speed_hz: 50.0 });
    assert!(matches!(r, Err(FeatureError::Empty { .. })), "{r:?}");
}

#[test]
fn bad_rates_are_typed_errors() {
    let x: Vec<f64> = (0..5000).map(|i| (i as f64 * 0.3).sin()).collect();
    for fs in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let r = compute_features(&x, &x, fs, AngleReference::Speed { speed_hz: 50.0 });
        assert!(
            matches!(r, Err(FeatureError::BadSampleRate { .. })),
            "{r:?}"
        );
    }
    for sp in [0.0, -1.0, f64::NAN, f64::INFINITY, 101.0] {
        let r = compute_features(&x, &x, 1000.0, AngleReference::Speed { speed_hz: sp });
        assert!(
            matches!(r, Err(FeatureError::BadSpeed { .. })),
            "{sp}: {r:?}"
        );
    }
    let r = compute_features(
        &x,
        &x[..4000],
        1000.0,
        AngleReference::Speed { speed_hz: 50.0 },
    );
    assert!(
        matches!(r, Err(FeatureError::LengthMismatch { .. })),
        "{r:?}"
    );
}
