//! The rigid-ring rub model (paper section 3.5, eqs. 9–10; the classical
//! model of e.g. Black 1968 and Choy & Padovan 1987): a massless rigid ring on
//! an isotropic elastic support of stiffness k, radial clearance r0, friction
//! μ. With r the disk-centre distance from the ring centre, the disk feels
//! F_n = H(r − r0) k (r − r0) along −r̂ and friction −μ F_n sgn(v_rel) t̂,
//! v_rel = ω R_disk + v·t̂ (see the [`crate::contact`] module doc).

use super::{ClearanceGeometry, Friction, Vec2, dot, tangent};

/// Partial derivatives of the ring's force on the disk (2-vector) with
/// respect to the disk centre's position and velocity (2×2 each), for
/// Newton's method. Zero out of contact.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RingContactJacobian {
    /// ∂F/∂p_disk.
    pub d_position: [[f64; 2]; 2],
    /// ∂F/∂v_disk.
    pub d_velocity: [[f64; 2]; 2],
}

/// The rigid ring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidRing {
    /// Support stiffness k, N/m (paper: 1e7).
    pub stiffness_n_per_m: f64,
    /// Radial clearance r0, m (paper: 10 mm).
    pub clearance_m: f64,
    /// Friction law (paper: μ = 0.1).
    pub friction: Friction,
    /// Position of the ring centre.
    pub geometry: ClearanceGeometry,
}

/// The contact force on the disk and its state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RingContact {
    /// Force on the disk (x, y), N.
    pub force_n: Vec2,
    /// Normal force magnitude, N (0 out of contact).
    pub normal_n: f64,
    /// Penetration r − r0 (positive in contact), m.
    pub penetration_m: f64,
    /// Sliding velocity v_rel, m/s.
    pub slip_m_per_s: f64,
}

impl RingContact {
    /// Out of contact: no force, the (non-positive) `penetration_m`.
    fn clear(penetration_m: f64) -> Self {
        RingContact {
            penetration_m,
            ..RingContact::default()
        }
    }
}

impl RigidRing {
    /// Contact force on a disk of rim radius `disk_radius_m` spinning at
    /// `spin_rad_s`, centre at `p` with velocity `v`.
    pub fn force(&self, p: Vec2, v: Vec2, spin_rad_s: f64, disk_radius_m: f64) -> RingContact {
        self.force_about(self.geometry.centre_m(), p, v, spin_rad_s, disk_radius_m)
    }

    /// [`Self::force`] with the ring centre `c` (= `self.geometry.centre_m()`)
    /// computed once by the caller: the time loop evaluates the law several
    /// times per step.
    pub fn force_about(
        &self,
        c: Vec2,
        p: Vec2,
        v: Vec2,
        spin_rad_s: f64,
        disk_radius_m: f64,
    ) -> RingContact {
        match self.frame(c, p, v, spin_rad_s, disk_radius_m) {
            Ok(f) => self.contact_in(&f, self.friction.sign(f.slip_m_per_s)),
            Err(penetration_m) => RingContact::clear(penetration_m),
        }
    }

    /// [`Self::force_about`] and its Jacobian, in one pass. With Δp = p − c,
    /// r = |Δp|, n̂ = Δp/r, t̂ = R₉₀ n̂, N = k (r − r0),
    /// T = μ N sgn_ε(v_rel) and F = −N n̂ − T t̂: ∂n̂/∂p = (I − n̂n̂ᵀ)/r,
    /// ∂N/∂p = k n̂ᵀ, ∂v_rel/∂p = vᵀ R₉₀ ∂n̂/∂p and ∂v_rel/∂v = t̂ᵀ.
    pub fn force_and_jacobian_about(
        &self,
        c: Vec2,
        p: Vec2,
        v: Vec2,
        spin_rad_s: f64,
        disk_radius_m: f64,
    ) -> (RingContact, RingContactJacobian) {
        let f = match self.frame(c, p, v, spin_rad_s, disk_radius_m) {
            Ok(f) => f,
            Err(penetration_m) => {
                let contact = RingContact::clear(penetration_m);
                return (contact, RingContactJacobian::default());
            }
        };
        let (s, ds) = self.friction.sign_and_derivative(f.slip_m_per_s);
        let contact = self.contact_in(&f, s);
        let (n, t, r) = (f.normal, f.tangent, f.distance_m);
        let (mu, normal) = (self.friction.coefficient, contact.normal_n);
        let tangential = mu * normal * s;
        // ∂n̂/∂p and ∂t̂/∂p = R₉₀ ∂n̂/∂p
        let dn = |a: usize, b: usize| (f64::from(a == b) - n[a] * n[b]) / r;
        let dt = |a: usize, b: usize| if a == 0 { -dn(1, b) } else { dn(0, b) };
        let mut jac = RingContactJacobian::default();
        for b in 0..2 {
            let dnormal_b = self.stiffness_n_per_m * n[b];
            let dslip_b = v[0] * dt(0, b) + v[1] * dt(1, b);
            let dtangential_b = mu * (s * dnormal_b + normal * ds * dslip_b);
            let dtangential_v = mu * normal * ds * t[b];
            for a in 0..2 {
                jac.d_position[a][b] = -n[a] * dnormal_b
                    - normal * dn(a, b)
                    - t[a] * dtangential_b
                    - tangential * dt(a, b);
                jac.d_velocity[a][b] = -t[a] * dtangential_v;
            }
        }
        (contact, jac)
    }

    /// The contact frame of a disk centre at `p` (velocity `v`) against the
    /// ring centred at `c`, or the (non-positive) penetration when out of
    /// contact.
    fn frame(
        &self,
        c: Vec2,
        p: Vec2,
        v: Vec2,
        spin_rad_s: f64,
        disk_radius_m: f64,
    ) -> Result<Frame, f64> {
        let rel = [p[0] - c[0], p[1] - c[1]];
        let r = dot(rel, rel).sqrt();
        let penetration = r - self.clearance_m;
        if penetration <= 0.0 || r == 0.0 {
            return Err(penetration);
        }
        let n = [rel[0] / r, rel[1] / r];
        let t = tangent(n);
        Ok(Frame {
            distance_m: r,
            normal: n,
            tangent: t,
            penetration_m: penetration,
            slip_m_per_s: spin_rad_s * disk_radius_m + dot(v, t),
        })
    }

    /// The force in contact frame `f` for the friction sign `sign`.
    fn contact_in(&self, f: &Frame, sign: f64) -> RingContact {
        let (n, t) = (f.normal, f.tangent);
        let normal = self.stiffness_n_per_m * f.penetration_m;
        let friction = self.friction.coefficient * normal * sign;
        RingContact {
            force_n: [
                -normal * n[0] - friction * t[0],
                -normal * n[1] - friction * t[1],
            ],
            normal_n: normal,
            penetration_m: f.penetration_m,
            slip_m_per_s: f.slip_m_per_s,
        }
    }
}

/// Where and how the disk touches the ring.
struct Frame {
    /// Disk-centre distance r from the ring centre, m.
    distance_m: f64,
    /// n̂, from the ring centre towards the disk centre.
    normal: Vec2,
    /// t̂ = R₉₀ n̂.
    tangent: Vec2,
    /// r − r0 > 0, m.
    penetration_m: f64,
    /// v_rel, m/s.
    slip_m_per_s: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The analytic Jacobian against central finite differences, for a
    /// sliding contact, a nearly rolling one (v_rel a few ε, where the
    /// regularised sign's slope matters) and an eccentric ring.
    #[test]
    fn jacobian_matches_finite_differences() {
        let ring = |e: f64| RigidRing {
            stiffness_n_per_m: 1e7,
            clearance_m: 0.01,
            friction: Friction::coulomb(0.2),
            geometry: ClearanceGeometry::eccentric(e, 0.3),
        };
        let (spin, radius) = (100.0, 0.19);
        // The disk at 11.5 mm from the ring centre, 35° from +x.
        for (e, speed) in [(0.0, 3.0), (0.0, -18.97), (0.005, 3.0)] {
            let law = ring(e);
            let c = law.geometry.centre_m();
            let a = 35f64.to_radians();
            let p = [c[0] + 0.0115 * a.cos(), c[1] + 0.0115 * a.sin()];
            // velocity along the tangent (−sin, cos) plus a radial part
            let v = [
                -speed * a.sin() + 0.4 * a.cos(),
                speed * a.cos() + 0.4 * a.sin(),
            ];
            let (contact, jac) = law.force_and_jacobian_about(c, p, v, spin, radius);
            assert!(contact.normal_n > 0.0);
            for b in 0..2 {
                let (hp, hv) = (1e-9, 1e-6);
                let shifted = |dp: f64, dv: f64| {
                    let (mut q, mut w) = (p, v);
                    q[b] += dp;
                    w[b] += dv;
                    law.force_about(c, q, w, spin, radius).force_n
                };
                let (fp, fm) = (shifted(hp, 0.0), shifted(-hp, 0.0));
                let (gp, gm) = (shifted(0.0, hv), shifted(0.0, -hv));
                for a in 0..2 {
                    let fd = (fp[a] - fm[a]) / (2.0 * hp);
                    assert!(
                        (fd - jac.d_position[a][b]).abs() <= 1e-5 * 1e7,
                        "e {e} v {speed} dp[{a}][{b}]: fd {fd} vs {}",
                        jac.d_position[a][b]
                    );
                    let fdv = (gp[a] - gm[a]) / (2.0 * hv);
                    let scale = jac.d_velocity[a][b].abs().max(1.0);
                    assert!(
                        (fdv - jac.d_velocity[a][b]).abs() <= 1e-4 * scale,
                        "e {e} v {speed} dv[{a}][{b}]: fd {fdv} vs {}",
                        jac.d_velocity[a][b]
                    );
                }
            }
        }
        // Out of contact: zero.
        let law = ring(0.0);
        let (_, jac) =
            law.force_and_jacobian_about([0.0; 2], [0.005, 0.0], [1.0, 0.0], spin, radius);
        assert_eq!(jac, RingContactJacobian::default());
    }
}
