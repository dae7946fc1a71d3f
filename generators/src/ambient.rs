//! The ambient force on a machine's frame: the vibration its surroundings
//! (process flow, neighbouring machines, the floor) put into it, so that no
//! sensor of a healthy machine reads a pure tone.
//!
//! # Model
//!
//! Two independent stationary Gaussian processes, the force along x and
//! along y, each with a flat one-sided power spectral density
//! `S = F² / (f_high − f_low)` on `[f_low, f_high]` and nothing outside, so
//! that each has RMS `F`. They are synthesised on the solver's time grid by
//! the spectral representation method (Shinozuka & Deodatis, *Appl. Mech.
//! Rev.* 44, 1991): independent circular complex normal coefficients on
//! the FFT bins of the band, at positive and negative frequencies alike,
//! then one inverse FFT. The spectrum is symmetric, so the complex series'
//! real and imaginary parts are uncorrelated at every lag: the real part is
//! the x force, the imaginary part the y force. Each axis is finally scaled
//! so that its sample RMS is exactly `F`, the scenario's parameter.
//!
//! The synthesis length is the next power of two at or above the run's
//! sample count (a fast FFT size); the series is periodic with it, so the
//! period never shows inside a run, which uses the first `n` samples.

use rand::Rng;
use rand_distr::StandardNormal;
use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

/// The ambient force (x, y), N, at `n` instants `dt_s` apart from t = 0:
/// RMS `force_rms_n` per axis over the band `band_hz`, drawn from `rng`
/// (a scenario's `Purpose::Ambient` stream). All zeros when the RMS is 0
/// or no FFT bin falls in the band.
pub fn ambient_force(
    force_rms_n: f64,
    band_hz: [f64; 2],
    n: usize,
    dt_s: f64,
    rng: &mut impl Rng,
) -> Vec<[f64; 2]> {
    if force_rms_n <= 0.0 || n < 2 {
        return vec![[0.0; 2]; n];
    }
    let size = n.next_power_of_two();
    let df_hz = 1.0 / (size as f64 * dt_s);
    let in_band = |k: usize| {
        let f = k as f64 * df_hz;
        (band_hz[0]..=band_hz[1]).contains(&f) && 2 * k < size
    };
    let mut spectrum = vec![Complex::new(0.0, 0.0); size];
    for k in (1..size).filter(|&k| in_band(k)) {
        for bin in [k, size - k] {
            let (re, im): (f64, f64) = (rng.sample(StandardNormal), rng.sample(StandardNormal));
            spectrum[bin] = Complex::new(re, im);
        }
    }
    FftPlanner::new()
        .plan_fft_inverse(size)
        .process(&mut spectrum);
    spectrum.truncate(n);
    let rms = |part: &dyn Fn(&Complex<f64>) -> f64| {
        (spectrum.iter().map(|z| part(z).powi(2)).sum::<f64>() / n as f64).sqrt()
    };
    let (rx, ry) = (rms(&|z| z.re), rms(&|z| z.im));
    if rx == 0.0 || ry == 0.0 {
        return vec![[0.0; 2]; n];
    }
    let (sx, sy) = (force_rms_n / rx, force_rms_n / ry);
    spectrum.iter().map(|z| [z.re * sx, z.im * sy]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// The one-sided power of `x` per FFT bin (periodogram, x² summed to
    /// the series' mean square).
    fn power(x: &[f64]) -> Vec<f64> {
        let n = x.len();
        let mut z: Vec<Complex<f64>> = x.iter().map(|&v| Complex::new(v, 0.0)).collect();
        FftPlanner::new().plan_fft_forward(n).process(&mut z);
        let scale = 1.0 / (n as f64 * n as f64);
        (0..n / 2).map(|k| 2.0 * z[k].norm_sqr() * scale).collect()
    }

    /// At a power-of-two length (the synthesis length itself, so nothing is
    /// cut off): the RMS is the parameter to rounding on both axes; no
    /// power lies outside the band (to rounding: the synthesis puts none
    /// there); the
    /// two axes are uncorrelated (sample correlation within 4/√n, four
    /// standard errors of a zero correlation); each axis is Gaussian
    /// (excess kurtosis within 0.1 of 0: its standard error is √(24/n)
    /// ≈ 0.03 at n = 32 768, more with the band's correlation).
    #[test]
    fn ambient_force_has_its_rms_band_and_independent_axes() {
        let (n, dt) = (32_768, 1e-4);
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let f = ambient_force(250.0, [5.0, 1000.0], n, dt, &mut rng);
        let x: Vec<f64> = f.iter().map(|v| v[0]).collect();
        let y: Vec<f64> = f.iter().map(|v| v[1]).collect();
        let rms = |v: &[f64]| (v.iter().map(|a| a * a).sum::<f64>() / n as f64).sqrt();
        assert!((rms(&x) - 250.0).abs() < 1e-9 && (rms(&y) - 250.0).abs() < 1e-9);
        let p = power(&x);
        let df = 1.0 / (n as f64 * dt);
        let outside: f64 = p
            .iter()
            .enumerate()
            .filter(|(k, _)| !(5.0..=1000.0).contains(&(*k as f64 * df)))
            .map(|(_, v)| v)
            .sum();
        assert!(
            outside < 1e-20 * 250.0 * 250.0,
            "power outside the band {outside:e}"
        );
        let corr = x.iter().zip(&y).map(|(a, b)| a * b).sum::<f64>() / (n as f64 * 250.0 * 250.0);
        assert!(corr.abs() < 4.0 / (n as f64).sqrt(), "correlation {corr}");
        let kurt = x.iter().map(|a| a.powi(4)).sum::<f64>() / n as f64 / 250f64.powi(4) - 3.0;
        assert!(kurt.abs() < 0.1, "excess kurtosis {kurt}");
    }

    /// A length that is not a power of two is the first samples of the
    /// synthesis length's series, with the requested RMS.
    #[test]
    fn ambient_force_of_any_length_has_its_rms() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let f = ambient_force(40.0, [5.0, 1000.0], 30_001, 1e-4, &mut rng);
        assert_eq!(f.len(), 30_001);
        for axis in 0..2 {
            let ms = f.iter().map(|v| v[axis] * v[axis]).sum::<f64>() / f.len() as f64;
            assert!((ms.sqrt() - 40.0).abs() < 1e-9);
        }
    }

    /// No force, or a band with no FFT bin in it, is all zeros.
    #[test]
    fn ambient_force_without_a_level_or_a_band_is_zero() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        assert!(
            ambient_force(0.0, [5.0, 1000.0], 100, 1e-4, &mut rng)
                .iter()
                .all(|v| *v == [0.0; 2])
        );
        assert!(
            ambient_force(10.0, [1.0, 2.0], 100, 1e-4, &mut rng)
                .iter()
                .all(|v| *v == [0.0; 2])
        );
    }
}
