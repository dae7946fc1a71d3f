//! The rub-impact laws between the disk rim and the casing.
//!
//! * [`multi_node`] — the paper's law (Liu, Lu & Feng 2026, eqs. 1–6):
//!   each casing node of the rub ring that lies inside the disk rim is pushed
//!   out along the disk-centre-to-node line with a penalty k_c·d, and Coulomb
//!   friction μ·k_c·d acts along the tangent against the sliding velocity;
//!   the opposite forces act on the casing nodes.
//! * [`rigid_ring`] — the classical model (paper eqs. 9–10): a massless
//!   rigid ring on an elastic support, force only when the whirl radius
//!   exceeds the clearance.
//! * [`friction`] — the regularised sign function both laws use.
//! * [`geometry`] — concentric or eccentric clearance.
//!
//! Sign conventions: spin is about +z (x towards y). For a unit vector n̂
//! from the disk centre to the contact point, t̂ = ẑ × n̂ = (−n_y, n_x) is
//! the direction in which the disk surface moves there. The sliding velocity
//! of the disk surface relative to the casing is
//! v_rel = ω R_disk + (v_disk − v_casing)·t̂, which for a circular forward
//! whirl Ω at radius r_disk is the paper's v_rel = ω R_disk + Ω r_disk.
//! Friction on the disk is −μ F_n sgn(v_rel) t̂.

pub mod friction;
pub mod geometry;
pub mod multi_node;
pub mod rigid_ring;

pub use friction::Friction;
pub use geometry::ClearanceGeometry;
pub use multi_node::{
    DiskKinematics, NodeContact, NodeContactJacobian, node_contact_force, node_contact_jacobian,
    node_contact_principal_stiffness,
};
pub use rigid_ring::{RigidRing, RingContactJacobian};

/// A 2-vector (x, y) in m, m/s or N.
pub type Vec2 = [f64; 2];

/// Unit tangent t̂ = ẑ × n̂ for a unit normal n̂.
pub fn tangent(n: Vec2) -> Vec2 {
    [-n[1], n[0]]
}

/// Dot product.
pub fn dot(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
