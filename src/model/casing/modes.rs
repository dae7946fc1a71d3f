//! Casing modes and their (m, n) identification.

use serde::Serialize;

/// Which translation dominates a mode shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Component {
    /// Radial (shell bending / breathing).
    Radial,
    /// Tangential (torsion, in-plane shear).
    Tangential,
    /// Axial (extension).
    Axial,
}

impl Component {
    /// The name, as in JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Component::Radial => "radial",
            Component::Tangential => "tangential",
            Component::Axial => "axial",
        }
    }
}

/// One distinct casing mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CasingMode {
    /// Natural frequency, Hz (negative only for round-off of rigid-body modes).
    pub freq_hz: f64,
    /// Axial half-wave count: one plus the sign changes of the dominant
    /// translation along the axis.
    pub m: usize,
    /// Circumferential wave number (the cyclic harmonic).
    pub n: usize,
    /// 2 for the cos nθ / sin nθ pair (0 < n < N/2), else 1.
    pub multiplicity: usize,
    /// The dominant translation.
    pub dominant: Component,
}

/// Identify (m, dominant component) from a complex line shape (a, b): the
/// dominant translation's axial profile is rotated to its best real phase
/// and its sign changes counted, ignoring values below 5 % of its peak
/// (nodes near a nodal circle or a clamped end).
pub fn identify_mode(shape: &(Vec<f64>, Vec<f64>), nodes: usize) -> (usize, Component) {
    let profile = |k: usize| -> Vec<(f64, f64)> {
        (0..nodes)
            .map(|j| (shape.0[6 * j + k], shape.1[6 * j + k]))
            .collect()
    };
    let energy = |p: &[(f64, f64)]| p.iter().map(|(a, b)| a * a + b * b).sum::<f64>();
    let comps = [Component::Radial, Component::Tangential, Component::Axial];
    let (k, comp) = (0..3)
        .map(|k| (k, comps[k]))
        .max_by(|x, y| energy(&profile(x.0)).total_cmp(&energy(&profile(y.0))))
        .expect("three components");
    let p = profile(k);
    // Best real phase ψ: maximise Σ Re(p e^{-iψ})², ψ = arg(Σ p²) / 2.
    let (sr, si) = p.iter().fold((0.0, 0.0), |(sr, si), (a, b)| {
        (sr + a * a - b * b, si + 2.0 * a * b)
    });
    let psi = 0.5 * si.atan2(sr);
    let (c, s) = (psi.cos(), psi.sin());
    let real: Vec<f64> = p.iter().map(|(a, b)| a * c + b * s).collect();
    let peak = real.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let mut changes = 0;
    let mut last = 0.0;
    for v in real.into_iter().filter(|v| v.abs() > 0.05 * peak) {
        if last != 0.0 && v.signum() != last {
            changes += 1;
        }
        last = v.signum();
    }
    (changes + 1, comp)
}
