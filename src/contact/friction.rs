//! Coulomb friction with a regularised sign function.
//!
//! The paper uses sgn(v_rel) (eq. 4). A discontinuous sign makes an implicit
//! solver chatter when v_rel passes through zero (pure rolling, as in
//! dry-friction backward whirl). We use the algebraic regularisation
//! sgn_ε(v) = v / √(v² + ε²): odd, smooth, |sgn_ε| < 1, equal to sgn(v)
//! within 1 % once |v| > 7ε. With the default ε = 0.01 m/s against sliding
//! speeds ω R_disk of 20–120 m/s over the paper's speed range, it changes the
//! friction force by ε²/(2v²) < 2e-7 relative whenever the contact slides;
//! near rolling it acts as a stiff viscous tangential law (stick is
//! approximated by creep at ≈ ε). The test suite checks that halving ε does
//! not move the results (`tests/rub/friction_regularisation.rs`).

use serde::{Deserialize, Serialize};

/// Default regularisation velocity ε, m/s (see the module doc).
pub const DEFAULT_REGULARISATION_M_PER_S: f64 = 0.01;

/// Coulomb friction parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Friction {
    /// Friction coefficient μ (paper: 0.1).
    pub coefficient: f64,
    /// Regularisation velocity ε of sgn_ε(v) = v/√(v² + ε²), m/s.
    pub regularisation_m_per_s: f64,
}

impl Friction {
    /// Friction with coefficient μ and the default regularisation.
    pub fn coulomb(coefficient: f64) -> Self {
        Friction {
            coefficient,
            regularisation_m_per_s: DEFAULT_REGULARISATION_M_PER_S,
        }
    }

    /// The regularised sign of the sliding velocity.
    pub fn sign(&self, v_rel_m_per_s: f64) -> f64 {
        let eps = self.regularisation_m_per_s;
        if eps <= 0.0 {
            return v_rel_m_per_s.signum() * f64::from(v_rel_m_per_s != 0.0);
        }
        v_rel_m_per_s / (v_rel_m_per_s * v_rel_m_per_s + eps * eps).sqrt()
    }

    /// [`Self::sign`] and [`Self::sign_derivative`] together (one square
    /// root).
    pub fn sign_and_derivative(&self, v_rel_m_per_s: f64) -> (f64, f64) {
        let eps = self.regularisation_m_per_s;
        if eps <= 0.0 {
            return (self.sign(v_rel_m_per_s), 0.0);
        }
        let q = v_rel_m_per_s * v_rel_m_per_s + eps * eps;
        let root = q.sqrt();
        (v_rel_m_per_s / root, eps * eps / (q * root))
    }

    /// d sgn_ε / dv = ε² / (v² + ε²)^{3/2} (0 for the unregularised sign).
    pub fn sign_derivative(&self, v_rel_m_per_s: f64) -> f64 {
        let eps = self.regularisation_m_per_s;
        if eps <= 0.0 {
            return 0.0;
        }
        let q = v_rel_m_per_s * v_rel_m_per_s + eps * eps;
        eps * eps / (q * q.sqrt())
    }
}
