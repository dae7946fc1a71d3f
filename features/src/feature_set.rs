//! The feature set: the single list of every indicator (name, unit,
//! definition) and the function that computes them for an x/y probe pair.
//!
//! Per-channel indicators appear twice, prefixed `x_` and `y_`; pair
//! indicators (full spectrum, orbit, periodicity) appear once. Names carry
//! their unit (`_hz`, `_rad`); amplitudes are in the unit of the input
//! signal ("signal units", e.g. m for displacement probes).

use crate::asynchronous::{async_peaks, nonsync_energy_fraction};
use crate::error::{FeatureError, Result};
use crate::full_spectrum::full_spectrum_features;
use crate::input::{abs_max, safe_ratio, scaled, validate_fs, validate_signal};
use crate::orbit::{orbit_features, raw_radii};
use crate::order_spectrum::{OrderSpectrum, band_hi};
use crate::order_track::{AngleReference, ResamplePlan};
use crate::orders::{measured_1x_hz, synchronous_orders};
use crate::pair_transform::pair_transform;
use crate::periodicity::periodicity;
use crate::sidebands::sidebands;
use crate::spectrum::MIN_SPECTRUM_LEN;
use crate::stats::time_stats;
use crate::subsync::sub_synchronous;
use crate::window::Window;
use realfft::RealFftPlanner;
use rustfft::FftPlanner;

/// Unit string of amplitudes: the unit of the input signal.
pub const SIGNAL_UNITS: &str = "signal units";

/// Whether an indicator is computed per channel or per probe pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// Computed for `x` and for `y`; the name is prefixed `x_` / `y_`.
    Channel,
    /// Computed once from the pair.
    Pair,
}

/// Definition of one indicator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FeatureDef {
    /// Name without channel prefix (unit in the name where it has one).
    pub name: &'static str,
    /// Unit: "Hz", "rad", "orders", "1" (dimensionless), "count", "code",
    /// or [`SIGNAL_UNITS`].
    pub unit: &'static str,
    /// Per channel or per pair.
    pub scope: Scope,
    /// Formula / definition.
    pub definition: &'static str,
}

const fn ch(name: &'static str, unit: &'static str, definition: &'static str) -> FeatureDef {
    FeatureDef {
        name,
        unit,
        scope: Scope::Channel,
        definition,
    }
}

const fn pair(name: &'static str, unit: &'static str, definition: &'static str) -> FeatureDef {
    FeatureDef {
        name,
        unit,
        scope: Scope::Pair,
        definition,
    }
}

const SU: &str = SIGNAL_UNITS;

/// How the spectra behind the indicators are computed (for metadata and docs).
pub const ANALYSIS: &str = "Signals are order-tracked (4-point cubic Lagrange resampling to P >= fs/f_rot points per revolution, \
angle 0 at the first sample or at the keyphasor pulse) over M whole revolutions, M the largest multiple of 6 available (M >= 12). \
Spectra: periodic Hann window over the M revolutions, amplitude-corrected (x 2/sum(w)), resolution 1/M orders; \
every order j/6 is an exact bin. Band: orders [2/M, min(10, 0.9 * fs/(2 f_rot))]. \
Peaks between bins: exact Hann three-bin estimator. Noise floor: median bin amplitude of the band; \
significant = above max(4 x floor, 1e-4 x band maximum). \
Orbit-shape and Poincaré indicators use the orbit band-limited to the same band (DFT brick-wall), \
skipping the first and last revolution.";

/// Every indicator, in output order (channel indicators once, unprefixed).
pub const FEATURES: &[FeatureDef] = &[
    ch("mean", SU, "x̄ = (1/N) Σ x_n over the raw samples"),
    ch("rms", SU, "√((1/N) Σ (x_n − x̄)²)"),
    ch("peak", SU, "max |x_n − x̄|"),
    ch("crest", "1", "peak / rms"),
    ch(
        "kurtosis",
        "1",
        "(1/N) Σ (x_n − x̄)⁴ / rms⁴ (3 for Gaussian noise, 1.5 for a sine)",
    ),
    ch(
        "amp_1x",
        SU,
        "|X(1X)|: amplitude of order 1 (exact bin M), async-peak leakage removed",
    ),
    ch(
        "phase_1x_rad",
        "rad",
        "arg X(1X), cosine convention x = A cos(θ + φ), θ = 0 at the first sample or keyphasor pulse",
    ),
    ch("amp_2x", SU, "|X(2X)|, as amp_1x at order 2"),
    ch("phase_2x_rad", "rad", "arg X(2X), x = A cos(2θ + φ)"),
    ch("amp_3x", SU, "|X(3X)|"),
    ch("phase_3x_rad", "rad", "arg X(3X), x = A cos(3θ + φ)"),
    ch("amp_4x", SU, "|X(4X)|"),
    ch("phase_4x_rad", "rad", "arg X(4X), x = A cos(4θ + φ)"),
    ch(
        "freq_1x_hz",
        "Hz",
        "frequency of the 1X peak, Hann three-bin estimate about bin M (equals f_rot when the speed is right)",
    ),
    ch("ratio_2x_1x", "1", "amp_2x / amp_1x (0 if amp_1x = 0)"),
    ch("ratio_3x_1x", "1", "amp_3x / amp_1x"),
    ch("ratio_4x_1x", "1", "amp_4x / amp_1x"),
    ch("amp_0_5x", SU, "|X(1/2 X)| (exact bin M/2)"),
    ch("amp_0_33x", SU, "|X(1/3 X)| (exact bin M/3)"),
    ch("amp_0_67x", SU, "|X(2/3 X)|"),
    ch("amp_1_5x", SU, "|X(3/2 X)|"),
    ch(
        "amp_family_half",
        SU,
        "√(Σ |X(o)|²), o ∈ {1/2, 3/2, 5/2, 7/2}",
    ),
    ch(
        "amp_family_third",
        SU,
        "√(Σ |X(j/3)|²), j = 1..11, j not a multiple of 3",
    ),
    ch("ratio_0_5x_1x", "1", "amp_0_5x / amp_1x"),
    ch("ratio_0_33x_1x", "1", "amp_0_33x / amp_1x"),
    ch(
        "freq_async_hz",
        "Hz",
        "frequency f_a of the largest significant peak outside the ±1-bin lobes of integer orders (0 if none)",
    ),
    ch("order_async", "orders", "f_a / f_rot"),
    ch(
        "amp_async",
        SU,
        "amplitude of that peak (exact Hann kernel correction)",
    ),
    ch("ratio_async_1x", "1", "amp_async / amp_1x"),
    ch(
        "freq_async2_hz",
        "Hz",
        "second-largest non-synchronous peak frequency (0 if none)",
    ),
    ch("amp_async2", SU, "its amplitude"),
    ch(
        "freq_async3_hz",
        "Hz",
        "third-largest non-synchronous peak frequency (0 if none)",
    ),
    ch("amp_async3", SU, "its amplitude"),
    ch(
        "frac_energy_nonsync",
        "1",
        "Σ_{j ∉ sync lobes} |X_j|² / Σ_j |X_j|² over the band (sync lobe = bins kM−1..kM+1, k ≥ 1)",
    ),
    ch("noise_floor", SU, "median bin amplitude of the band"),
    ch(
        "sideband_count",
        "count",
        "number of orders |m ± n·o_a| (m = 0..4, n = 1..3; not o_a, not integer orders) with a bin within ±1 above the significance threshold",
    ),
    ch(
        "sideband_energy_frac",
        "1",
        "energy of bins within ±2 of the present sidebands / band energy",
    ),
    ch(
        "sideband_spacing_hz",
        "Hz",
        "median gap between consecutive members of {present sidebands, f_a, significant integer orders}, times f_rot (0 if < 2 members)",
    ),
    pair(
        "speed_mean_hz",
        "Hz",
        "rotation frequency f_rot used: the given speed, or the mean keyphasor pulse rate",
    ),
    pair("amp_fwd_1x", SU, "full spectrum Z of z = x + i·y: |Z(+1X)|"),
    pair("amp_rev_1x", SU, "|Z(−1X)|"),
    pair(
        "dir_index_1x",
        "1",
        "(F − R)/(F + R) with F = amp_fwd_1x, R = amp_rev_1x; in [−1, 1]",
    ),
    pair(
        "freq_async_whirl_hz",
        "Hz",
        "signed frequency of the largest significant full-spectrum peak outside integer-order lobes (negative = reverse whirl; 0 if none)",
    ),
    pair(
        "amp_fwd_async",
        SU,
        "|Z(+|f_a|)| with f_a = freq_async_whirl_hz",
    ),
    pair("amp_rev_async", SU, "|Z(−|f_a|)|"),
    pair("dir_index_async", "1", "(F − R)/(F + R) at |f_a|"),
    pair(
        "dir_index",
        "1",
        "(E_f − E_r)/(E_f + E_r), E_f = Σ |Z(+o)|², E_r = Σ |Z(−o)|² over the band",
    ),
    pair("frac_energy_reverse", "1", "E_r / (E_f + E_r)"),
    pair(
        "whirl_dir_code",
        "code",
        "+1 if dir_index ≥ 0.5 (forward), −1 if ≤ −0.5 (reverse), 0 otherwise (mixed)",
    ),
    pair("orbit_radius_max", SU, "max |z_n − z̄| over the raw samples"),
    pair(
        "whirl_radius_max",
        SU,
        "max |z_n| over the raw samples (from the coordinate origin)",
    ),
    pair(
        "orbit_radius_modulation",
        "1",
        "√2·std(r)/mean(r), r = |z − z̄| of the band-limited order-tracked orbit, first and last revolution skipped (Δ/r̄ for r = r̄ + Δ cos)",
    ),
    pair(
        "orbit_lobes_per_rev",
        "orders",
        "dominant order of r − r̄ (radius maxima per revolution; 2 for an ellipse, |f_a − f_rot|/f_rot for eq. 8); 0 if circular",
    ),
    pair(
        "orbit_shape_code",
        "code",
        "0 circular (modulation < 0.1), 1 elliptical (two largest full-spectrum peaks at +f and −f), 2 lobed",
    ),
    pair(
        "period_n",
        "count",
        "period in revolutions from the Poincaré points P_k = z(2πk) of the band-limited orbit (first and last revolution skipped): 1 if spread ≤ 0.15, else smallest n ≤ 8 with e_n ≤ 0.1; 0 if none",
    ),
    pair(
        "periodicity_code",
        "code",
        "0 period-n, 1 quasi-periodic (roughness ≤ 0.2), 2 irregular",
    ),
    pair(
        "poincare_spread",
        "1",
        "S/R: RMS scatter of P_k about their mean over the RMS orbit radius",
    ),
    pair(
        "poincare_mismatch",
        "1",
        "min over n = 2..8 of e_n = √(Σ|P_k − P̄_{k mod n}|² / Σ|P_k − P̄|²)",
    ),
    pair(
        "poincare_roughness",
        "1",
        "RMS(ρ_{j+1} − ρ_j)/mean(ρ) of the Poincaré radii ρ about P̄, sorted by angle (cyclic)",
    ),
];

/// Every output indicator in order with its definition: channel indicators
/// with `x_` then `y_` prefix, then pair indicators.
pub fn expanded_features() -> Vec<(String, &'static FeatureDef)> {
    let mut out = Vec::new();
    for prefix in ["x_", "y_"] {
        out.extend(
            FEATURES
                .iter()
                .filter(|d| d.scope == Scope::Channel)
                .map(|d| (format!("{prefix}{}", d.name), d)),
        );
    }
    out.extend(
        FEATURES
            .iter()
            .filter(|d| d.scope == Scope::Pair)
            .map(|d| (d.name.to_string(), d)),
    );
    out
}

/// Full output names in order (as [`expanded_features`]).
pub fn feature_names() -> Vec<String> {
    expanded_features().into_iter().map(|(n, _)| n).collect()
}

/// Markdown table of every indicator (name, unit, scope, definition); the
/// source of `docs/indicators.md`.
pub fn markdown_table() -> String {
    let mut s = String::from("| name | unit | scope | definition |\n|---|---|---|---|\n");
    for d in FEATURES {
        let (name, scope) = match d.scope {
            Scope::Channel => (format!("`x_{0}`, `y_{0}`", d.name), "per channel"),
            Scope::Pair => (format!("`{}`", d.name), "probe pair"),
        };
        s.push_str(&format!(
            "| {name} | {} | {scope} | {} |\n",
            d.unit,
            d.definition.replace('|', "\\|")
        ));
    }
    s
}

/// Computed indicators: names (as [`feature_names`]) and values, all finite.
#[derive(Debug, Clone, PartialEq)]
pub struct FeatureValues {
    /// `(name, value)` in output order.
    pub entries: Vec<(String, f64)>,
}

impl FeatureValues {
    /// Value of the indicator `name`, if it exists.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.entries
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
    }
}

/// Computes the feature set, reusing FFT plans across calls.
pub struct FeatureExtractor {
    real: RealFftPlanner<f64>,
    complex: FftPlanner<f64>,
    /// Hann coefficients of the last analysis length (reused while it repeats).
    hann: Vec<f64>,
    /// The analysis shape (revolutions, points per revolution) the planners
    /// were last used for.
    planned_for: Option<(usize, usize)>,
}

impl Default for FeatureExtractor {
    fn default() -> Self {
        Self::new()
    }
}

impl std::fmt::Debug for FeatureExtractor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("FeatureExtractor")
    }
}

impl FeatureExtractor {
    /// A new extractor with empty plan caches.
    pub fn new() -> Self {
        Self {
            real: RealFftPlanner::new(),
            complex: FftPlanner::new(),
            hann: Vec::new(),
            planned_for: None,
        }
    }

    /// Compute every indicator for the probe pair `x`, `y` (signal units)
    /// sampled at `fs_hz`, with the shaft angle from `reference`.
    ///
    /// Errors: empty, too short, constant or non-finite channels, unequal
    /// lengths, bad sample rate or speed, unusable keyphasor, fewer than 12
    /// whole revolutions.
    pub fn compute(
        &mut self,
        x: &[f64],
        y: &[f64],
        fs_hz: f64,
        reference: AngleReference<'_>,
    ) -> Result<FeatureValues> {
        validate_fs(fs_hz)?;
        validate_signal("x", x, MIN_SPECTRUM_LEN)?;
        validate_signal("y", y, MIN_SPECTRUM_LEN)?;
        if x.len() != y.len() {
            return Err(FeatureError::LengthMismatch {
                len_x: x.len(),
                len_y: y.len(),
            });
        }
        let plan = ResamplePlan::new(x.len(), fs_hz, reference)?;
        // One common scale so the orbit geometry is preserved; amplitudes are
        // scaled back at the end.
        let scale = abs_max(x).max(abs_max(y));
        let xs = scaled(x, scale);
        let ys = scaled(y, scale);
        let speed = plan.speed_hz;
        if self.hann.len() != plan.len() {
            self.hann = Window::Hann.coefficients(plan.len());
        }
        // RustFFT's planners pick some algorithms by the plans they already
        // hold, so a length's result could depend, in the last digits, on
        // the lengths transformed before. Fresh planners for every new
        // analysis shape (which fixes every transform length) make the
        // result a function of the input alone, whatever the extractor did
        // before; repeated shapes still reuse their plans.
        let shape = (plan.revs, plan.points_per_rev);
        if self.planned_for != Some(shape) {
            self.real = RealFftPlanner::new();
            self.complex = FftPlanner::new();
            self.planned_for = Some(shape);
        }
        let hann = &self.hann;
        let mut raw: Vec<(String, f64, bool)> = Vec::with_capacity(2 * FEATURES.len());
        let (xr, yr) = (plan.resample(&xs), plan.resample(&ys));
        let band_hi = band_hi(&plan, fs_hz, xr.len() / 2 + 1);
        let pt = pair_transform(&mut self.complex, &xr, &yr, plan.revs, band_hi);
        for (prefix, sig, spec) in [("x_", &xs, pt.x), ("y_", &ys, pt.y)] {
            let os = OrderSpectrum::from_spectrum(spec, &plan, fs_hz);
            channel_features(prefix, sig, &os, &mut raw);
        }
        let full = pt.full;
        let (bx, by) = (pt.band_x, pt.band_y);
        let fsf = full_spectrum_features(&full, speed);
        let orb = orbit_features(
            &mut self.real,
            &bx,
            &by,
            hann,
            plan.points_per_rev,
            &full,
            raw_radii(&xs, &ys),
        );
        let per = periodicity(&bx, &by, plan.points_per_rev);
        let pair_values = [
            speed,
            fsf.amp_fwd_1x,
            fsf.amp_rev_1x,
            fsf.dir_index_1x,
            fsf.freq_async_whirl_hz,
            fsf.amp_fwd_async,
            fsf.amp_rev_async,
            fsf.dir_index_async,
            fsf.dir_index,
            fsf.frac_energy_reverse,
            fsf.whirl_dir_code,
            orb.orbit_radius_max,
            orb.whirl_radius_max,
            orb.orbit_radius_modulation,
            orb.orbit_lobes_per_rev,
            orb.orbit_shape_code,
            per.period_n,
            per.periodicity_code,
            per.poincare_spread,
            per.poincare_mismatch,
            per.poincare_roughness,
        ];
        let pair_defs = FEATURES.iter().filter(|d| d.scope == Scope::Pair);
        for (d, v) in pair_defs.zip(pair_values) {
            raw.push((d.name.to_string(), v, d.unit == SIGNAL_UNITS));
        }
        let entries = raw
            .into_iter()
            .map(|(n, v, is_amp)| {
                let v = if is_amp { v * scale } else { v };
                (n, if v.is_finite() { v } else { 0.0 })
            })
            .collect();
        Ok(FeatureValues { entries })
    }
}

fn channel_features(
    prefix: &str,
    sig: &[f64],
    os: &OrderSpectrum,
    out: &mut Vec<(String, f64, bool)>,
) {
    let st = time_stats(sig);
    let peaks = async_peaks(os, 3);
    let orders = synchronous_orders(os, 4, &peaks);
    let sub = sub_synchronous(os, &peaks);
    let a1 = orders[0].amplitude;
    let speed = os.speed_hz;
    let pk = |i: usize| peaks.get(i).map_or((0.0, 0.0), |p| (p.freq, p.amplitude));
    let (o_a, amp_a) = pk(0);
    let (o_2, amp_2) = pk(1);
    let (o_3, amp_3) = pk(2);
    let sb = sidebands(os, o_a);
    let values = [
        st.mean,
        st.rms,
        st.peak,
        st.crest,
        st.kurtosis,
        a1,
        orders[0].phase_rad,
        orders[1].amplitude,
        orders[1].phase_rad,
        orders[2].amplitude,
        orders[2].phase_rad,
        orders[3].amplitude,
        orders[3].phase_rad,
        measured_1x_hz(os),
        safe_ratio(orders[1].amplitude, a1),
        safe_ratio(orders[2].amplitude, a1),
        safe_ratio(orders[3].amplitude, a1),
        sub.amp_0_5x,
        sub.amp_0_33x,
        sub.amp_0_67x,
        sub.amp_1_5x,
        sub.amp_family_half,
        sub.amp_family_third,
        safe_ratio(sub.amp_0_5x, a1),
        safe_ratio(sub.amp_0_33x, a1),
        o_a * speed,
        o_a,
        amp_a,
        safe_ratio(amp_a, a1),
        o_2 * speed,
        amp_2,
        o_3 * speed,
        amp_3,
        nonsync_energy_fraction(os),
        os.floor(),
        sb.count as f64,
        sb.energy_frac,
        sb.spacing_hz,
    ];
    let defs = FEATURES.iter().filter(|d| d.scope == Scope::Channel);
    assert_eq!(defs.clone().count(), values.len());
    for (d, v) in defs.zip(values) {
        out.push((format!("{prefix}{}", d.name), v, d.unit == SIGNAL_UNITS));
    }
}

/// Compute the feature set once (builds fresh FFT plans; use
/// [`FeatureExtractor`] to reuse them over many windows).
pub fn compute_features(
    x: &[f64],
    y: &[f64],
    fs_hz: f64,
    reference: AngleReference<'_>,
) -> Result<FeatureValues> {
    FeatureExtractor::new().compute(x, y, fs_hz, reference)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_match_definitions() {
        let names = feature_names();
        let mut sorted = names.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), names.len());
        let n_ch = FEATURES
            .iter()
            .filter(|d| d.scope == Scope::Channel)
            .count();
        let n_pair = FEATURES.len() - n_ch;
        assert_eq!(names.len(), 2 * n_ch + n_pair);
    }

    /// The computed values come out in the order of the definitions.
    #[test]
    fn computed_names_follow_definitions() {
        let fs = 2000.0;
        let x: Vec<f64> = (0..4000)
            .map(|n| (0.3 * n as f64).sin() + (0.05 * n as f64).cos())
            .collect();
        let y: Vec<f64> = x.iter().rev().copied().collect();
        let f = compute_features(&x, &y, fs, AngleReference::Speed { speed_hz: 20.0 }).unwrap();
        let names: Vec<String> = f.entries.iter().map(|(n, _)| n.clone()).collect();
        assert_eq!(names, feature_names());
    }
}
