//! The spectra table `FILE.spectra.parquet`: the steady-state amplitude
//! spectra of the disk and casing-probe y signals, one row per (speed,
//! bin), each speed's bins contiguous, of every speed that succeeded (the
//! data of `rubgen plot waterfall`).

use crate::io::Column;
use crate::pipeline::sweep::speed_run::SpeedResult;

/// Spin speed, Hz.
pub const SPEED_HZ: &str = "speed_hz";
/// Bin frequency, Hz.
pub const FREQ_HZ: &str = "freq_hz";
/// Disk y amplitude, m.
pub const ROTOR_AMP_M: &str = "rotor_amp_m";
/// Casing probe y amplitude, m.
pub const CASING_AMP_M: &str = "casing_amp_m";

/// The table's columns; a failed speed has no rows.
pub fn columns(results: &[SpeedResult]) -> Vec<(&'static str, Column)> {
    let (mut speed, mut freq, mut rotor, mut casing) = (vec![], vec![], vec![], vec![]);
    for res in results {
        let Some(data) = res.data() else { continue };
        let sp = &data.spectra;
        speed.extend(std::iter::repeat_n(res.speed_hz, sp.freq_hz.len()));
        freq.extend_from_slice(&sp.freq_hz);
        rotor.extend_from_slice(&sp.rotor_amp_m);
        casing.extend_from_slice(&sp.casing_amp_m);
    }
    vec![
        (SPEED_HZ, Column::F64(speed)),
        (FREQ_HZ, Column::F64(freq)),
        (ROTOR_AMP_M, Column::F64(rotor)),
        (CASING_AMP_M, Column::F64(casing)),
    ]
}
