//! The paper's multi-node rub-impact law (Liu, Lu & Feng 2026, section 2.1,
//! eqs. 1–6), one casing node at a time.
//!
//! Casing node i sits at p_i (its undeformed position on the casing's inner
//! surface plus its displacement); the disk centre at p_d. With
//! r = |p_i − p_d| and n̂ = (p_i − p_d)/r, the penetration is
//! d = R_disk − r. If d > 0 the disk feels the normal force −k_c d n̂
//! (pushed away from the node) and the friction −μ k_c d sgn(v_rel) t̂ with
//! v_rel = ω R_disk + (v_d − v_i)·t̂; the node feels the opposite force
//! (eq. 5). The disk's total rub force is the sum over nodes (eq. 6).

use super::{Friction, Vec2, dot, tangent};

/// Contact between the disk and one casing node.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NodeContact {
    /// Force on the disk from this node (x, y), N; the node feels −force.
    pub force_n: Vec2,
    /// Normal force magnitude k_c·d, N (0 out of contact).
    pub normal_n: f64,
    /// Penetration d = R_disk − r, m (positive in contact).
    pub penetration_m: f64,
    /// Sliding velocity v_rel, m/s.
    pub slip_m_per_s: f64,
}

/// Kinematics of the disk for the contact law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiskKinematics {
    /// Centre position, m.
    pub position_m: Vec2,
    /// Centre velocity, m/s.
    pub velocity_m_per_s: Vec2,
    /// Spin speed ω, rad/s.
    pub spin_rad_s: f64,
    /// Rim radius R_disk, m.
    pub radius_m: f64,
}

/// The law of eqs. 1–6 for one node at `node_m` moving at `node_v`.
pub fn node_contact_force(
    disk: &DiskKinematics,
    node_m: Vec2,
    node_v: Vec2,
    stiffness_n_per_m: f64,
    friction: &Friction,
) -> NodeContact {
    let rel = [
        node_m[0] - disk.position_m[0],
        node_m[1] - disk.position_m[1],
    ];
    let r = dot(rel, rel).sqrt();
    let penetration = disk.radius_m - r;
    if penetration <= 0.0 || r == 0.0 {
        return NodeContact {
            penetration_m: penetration,
            ..NodeContact::default()
        };
    }
    let n = [rel[0] / r, rel[1] / r];
    let t = tangent(n);
    let dv = [
        disk.velocity_m_per_s[0] - node_v[0],
        disk.velocity_m_per_s[1] - node_v[1],
    ];
    let slip = disk.spin_rad_s * disk.radius_m + dot(dv, t);
    let normal = stiffness_n_per_m * penetration;
    let tangential = friction.coefficient * normal * friction.sign(slip);
    NodeContact {
        force_n: [
            -normal * n[0] - tangential * t[0],
            -normal * n[1] - tangential * t[1],
        ],
        normal_n: normal,
        penetration_m: penetration,
        slip_m_per_s: slip,
    }
}

/// Partial derivatives of the node law's force on the disk (2-vector) with
/// respect to the relative position p_node − p_disk and the relative
/// velocity v_disk − v_node (2×2 each), for Newton's method. Zero out of
/// contact. With r = |Δp|, n̂ = Δp/r, t̂ = R₉₀ n̂, d = R − r, N = k d,
/// T = μ N sgn_ε(v_rel), F = −N n̂ − T t̂:
/// ∂n̂/∂Δp = (I − n̂n̂ᵀ)/r, ∂N/∂Δp = −k n̂ᵀ, ∂v_rel/∂Δp = Δvᵀ R₉₀ ∂n̂/∂Δp,
/// ∂v_rel/∂Δv = t̂ᵀ.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NodeContactJacobian {
    /// ∂F/∂(p_node − p_disk).
    pub d_relative_position: [[f64; 2]; 2],
    /// ∂F/∂(v_disk − v_node).
    pub d_relative_velocity: [[f64; 2]; 2],
}

/// The law of [`node_contact_force`] and its Jacobian.
pub fn node_contact_jacobian(
    disk: &DiskKinematics,
    node_m: Vec2,
    node_v: Vec2,
    stiffness_n_per_m: f64,
    friction: &Friction,
) -> (NodeContact, NodeContactJacobian) {
    let c = node_contact_force(disk, node_m, node_v, stiffness_n_per_m, friction);
    if c.normal_n <= 0.0 {
        return (c, NodeContactJacobian::default());
    }
    let (r, n, t) = contact_frame(disk, node_m);
    let dv = [
        disk.velocity_m_per_s[0] - node_v[0],
        disk.velocity_m_per_s[1] - node_v[1],
    ];
    let mu = friction.coefficient;
    let s = friction.sign(c.slip_m_per_s);
    let ds = friction.sign_derivative(c.slip_m_per_s);
    // ∂n̂/∂Δp and ∂t̂/∂Δp = R₉₀ ∂n̂/∂Δp
    let dn = |a: usize, b: usize| (f64::from(a == b) - n[a] * n[b]) / r;
    let dt = |a: usize, b: usize| if a == 0 { -dn(1, b) } else { dn(0, b) };
    let mut jp = [[0.0; 2]; 2];
    let mut jv = [[0.0; 2]; 2];
    for b in 0..2 {
        let dn_b = -stiffness_n_per_m * n[b];
        let dslip_b = dv[0] * dt(0, b) + dv[1] * dt(1, b);
        let dt_b = mu * (s * dn_b + c.normal_n * ds * dslip_b);
        let tangential = mu * c.normal_n * s;
        let dt_v = mu * c.normal_n * ds * t[b];
        for a in 0..2 {
            jp[a][b] = -n[a] * dn_b - c.normal_n * dn(a, b) - t[a] * dt_b - tangential * dt(a, b);
            jv[a][b] = -t[a] * dt_v;
        }
    }
    (
        c,
        NodeContactJacobian {
            d_relative_position: jp,
            d_relative_velocity: jv,
        },
    )
}

/// Distance r from the disk centre to a node in contact, and the contact
/// frame there: the normal n̂ (disk centre to node) and the tangent t̂.
fn contact_frame(disk: &DiskKinematics, node_m: Vec2) -> (f64, Vec2, Vec2) {
    let rel = [
        node_m[0] - disk.position_m[0],
        node_m[1] - disk.position_m[1],
    ];
    let r = dot(rel, rel).sqrt();
    let n = [rel[0] / r, rel[1] / r];
    (r, n, tangent(n))
}

/// The principal part of the node law's stiffness ∂F/∂(p_node − p_disk)
/// as a rank-one dyad p qᵀ: with q = n̂ and p = k_c (n̂ + μ sgn_ε(v_rel) t̂),
/// it is the change of the normal force k_c·d along n̂ carried into the
/// normal and friction directions. The full stiffness
/// ([`node_contact_jacobian`]) adds the turning of n̂ and t̂ (terms of size
/// N/r and μN/r, a fraction d/r ≈ 1e-3 of k_c for a rim radius r and a
/// penetration d) and the slip dependence of the regularised sign (of size
/// μ N ε²/v_rel³, negligible while the rim slides much faster than ε).
/// `None` out of contact.
pub fn node_contact_principal_stiffness(
    disk: &DiskKinematics,
    node_m: Vec2,
    node_v: Vec2,
    stiffness_n_per_m: f64,
    friction: &Friction,
) -> Option<(Vec2, Vec2)> {
    let c = node_contact_force(disk, node_m, node_v, stiffness_n_per_m, friction);
    if c.normal_n <= 0.0 {
        return None;
    }
    let (_, n, t) = contact_frame(disk, node_m);
    let mu_s = friction.coefficient * friction.sign(c.slip_m_per_s);
    let p = [
        stiffness_n_per_m * (n[0] + mu_s * t[0]),
        stiffness_n_per_m * (n[1] + mu_s * t[1]),
    ];
    Some((p, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn disk_at(p: Vec2, v: Vec2) -> DiskKinematics {
        DiskKinematics {
            position_m: p,
            velocity_m_per_s: v,
            spin_rad_s: 100.0,
            radius_m: 0.19,
        }
    }

    /// A node on +x, 1 mm inside the rim: the disk is pushed towards −x with
    /// k·d, and with spin about +z the rim moves towards +y at the node, so
    /// friction on the disk points to −y with μ k d.
    #[test]
    fn force_directions_follow_the_paper() {
        let f = Friction::coulomb(0.1);
        let c = node_contact_force(
            &disk_at([0.011, 0.0], [0.0, 0.0]),
            [0.2, 0.0],
            [0.0, 0.0],
            1e7,
            &f,
        );
        assert!((c.penetration_m - 0.001).abs() < 1e-12);
        assert!((c.force_n[0] + 1e4).abs() < 1e-6, "{:?}", c.force_n);
        // friction is μ k d sgn_ε(19 m/s): sgn_ε differs from 1 by
        // ε²/(2v²) = 1.4e-7 at ε = 0.01 m/s, hence the 1e-3 N tolerance.
        assert!((c.force_n[1] + 1e3).abs() < 1e-3, "{:?}", c.force_n);
        assert!((c.slip_m_per_s - 19.0).abs() < 1e-12);
    }

    /// Out of contact: no force, whatever the velocities.
    #[test]
    fn no_force_outside_the_rim() {
        let f = Friction::coulomb(0.3);
        let c = node_contact_force(
            &disk_at([0.0, 0.0], [5.0, 1.0]),
            [0.2, 0.0],
            [0.0, 0.0],
            1e7,
            &f,
        );
        assert_eq!(c.force_n, [0.0, 0.0]);
        assert!((c.penetration_m + 0.01).abs() < 1e-12);
    }

    /// The analytic Jacobian against central finite differences, at a
    /// sliding and at a nearly rolling contact.
    #[test]
    fn jacobian_matches_finite_differences() {
        let f = Friction::coulomb(0.2);
        for vy in [3.0, -18.999] {
            let d = disk_at([0.004, 0.009], [0.5, vy]);
            let node = [0.2f64.cos() * 0.2, 0.2f64.sin() * 0.2];
            let nv = [0.01, -0.02];
            let (_, jac) = node_contact_jacobian(&d, node, nv, 1e7, &f);
            for b in 0..2 {
                let h = 1e-9;
                let mut np = node;
                np[b] += h;
                let mut nm = node;
                nm[b] -= h;
                let fp = node_contact_force(&d, np, nv, 1e7, &f).force_n;
                let fm = node_contact_force(&d, nm, nv, 1e7, &f).force_n;
                let mut dp = d;
                dp.velocity_m_per_s[b] += 1e-6;
                let mut dm = d;
                dm.velocity_m_per_s[b] -= 1e-6;
                let gp = node_contact_force(&dp, node, nv, 1e7, &f).force_n;
                let gm = node_contact_force(&dm, node, nv, 1e7, &f).force_n;
                for a in 0..2 {
                    let fd = (fp[a] - fm[a]) / (2.0 * h);
                    assert!(
                        (fd - jac.d_relative_position[a][b]).abs() <= 1e-5 * 1e7,
                        "vy {vy} dp[{a}][{b}]: fd {fd} vs {}",
                        jac.d_relative_position[a][b]
                    );
                    let fdv = (gp[a] - gm[a]) / 2e-6;
                    let scale = jac.d_relative_velocity[a][b].abs().max(1.0);
                    assert!(
                        (fdv - jac.d_relative_velocity[a][b]).abs() <= 1e-4 * scale,
                        "vy {vy} dv[{a}][{b}]: fd {fdv} vs {}",
                        jac.d_relative_velocity[a][b]
                    );
                }
            }
        }
    }

    /// Backward whirl fast enough to reverse the sliding direction: the
    /// friction on the disk changes sign with v_rel.
    #[test]
    fn friction_follows_the_sliding_direction() {
        let f = Friction::coulomb(0.1);
        // v_rel = ωR + v·t̂ = 19 + v_y (t̂ = +y at the +x node): v_y = −40 → −21 m/s
        let c = node_contact_force(
            &disk_at([0.011, 0.0], [0.0, -40.0]),
            [0.2, 0.0],
            [0.0, 0.0],
            1e7,
            &f,
        );
        assert!(c.slip_m_per_s < 0.0 && c.force_n[1] > 0.0, "{c:?}");
    }

    /// The principal dyad differs from the full stiffness by the turning of
    /// the contact frame alone: |Jp − p qᵀ| ≤ (1 + μ)·N/r entrywise (the
    /// two geometric terms of the doc, N = k_c d), here with d = 3.5 mm on
    /// a 0.19 m rim, a sliding contact (19 m/s ≫ ε), so the slip term is
    /// below 1e-12 of k_c.
    #[test]
    fn principal_stiffness_is_the_jacobian_up_to_frame_turning() {
        let mu = 0.2;
        let f = Friction::coulomb(mu);
        let d = disk_at([0.004, 0.009], [0.5, 3.0]);
        let node = [0.2f64.cos() * 0.192, 0.2f64.sin() * 0.192];
        let (c, jac) = node_contact_jacobian(&d, node, [0.0, 0.0], 1e7, &f);
        let (p, q) = node_contact_principal_stiffness(&d, node, [0.0, 0.0], 1e7, &f).unwrap();
        let r = d.radius_m - c.penetration_m;
        let bound = (1.0 + mu) * c.normal_n / r;
        let worst = (0..4)
            .map(|i| (jac.d_relative_position[i / 2][i % 2] - p[i / 2] * q[i % 2]).abs())
            .fold(0.0f64, f64::max);
        assert!(worst <= bound, "{worst} > {bound}");
        // ... and the geometric terms are really there (the bound is not slack
        // by orders of magnitude).
        assert!(worst >= 0.3 * c.normal_n / r, "{worst}");
        assert!(
            node_contact_principal_stiffness(&d, [0.3, 0.0], [0.0, 0.0], 1e7, &f).is_none(),
            "out of contact"
        );
    }
}
