//! The bifurcation points table `FILE.parquet`: one row per (speed,
//! revolution) of every speed that succeeded.

use crate::io::Column;
use crate::pipeline::sweep::speed_run::SpeedResult;

/// Spin speed, Hz.
pub const SPEED_HZ: &str = "speed_hz";
/// Revolution, 0 = the oldest of the last
/// [`POINTS_PER_SPEED`](crate::pipeline::sweep::POINTS_PER_SPEED).
pub const REVOLUTION: &str = "revolution";
/// Disk centre x once per revolution, m.
pub const DISK_X_M: &str = "disk_x_m";
/// Disk centre y once per revolution, m.
pub const DISK_Y_M: &str = "disk_y_m";
/// Distance of the disk centre from the bearing axis, m.
pub const RADIUS_M: &str = "radius_m";

/// The table's columns; a failed speed has no rows.
pub fn columns(results: &[SpeedResult]) -> Vec<(&'static str, Column)> {
    let (mut speed, mut rev, mut x, mut y, mut r) = (vec![], vec![], vec![], vec![], vec![]);
    for res in results {
        let Some(data) = res.data() else { continue };
        for (k, p) in data.poincare_m.iter().enumerate() {
            speed.push(res.speed_hz);
            rev.push(k as i64);
            x.push(p[0]);
            y.push(p[1]);
            r.push(p[0].hypot(p[1]));
        }
    }
    vec![
        (SPEED_HZ, Column::F64(speed)),
        (REVOLUTION, Column::I64(rev)),
        (DISK_X_M, Column::F64(x)),
        (DISK_Y_M, Column::F64(y)),
        (RADIUS_M, Column::F64(r)),
    ]
}
