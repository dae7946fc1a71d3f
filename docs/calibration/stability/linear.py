"""Continuous-contact steady backward whirl of the Jeffcott rotor in a massless elastic ring:
steady state, 3-state linearisation (r, rdot, psi=-phidot), eigenvalues, Routh test.
States: r, v=rdot, psi (backward whirl rate). In contact, N = k(r-r0) + cn*v.
  rddot   = r psi^2 - (c/m) v - w1^2 r - N/m
  psidot  = mu N/(m r) - 2 v psi / r - (c/m) psi
"""
import numpy as np
m, f1, r0, R, Om = 38.5, 47.2, 0.01, 0.19, 2*np.pi*70
w1 = 2*np.pi*f1

def steady(zeta, mu, k):
    q = 2*zeta/mu; x = (q+np.sqrt(q*q+4))/2; psi = x*w1
    r = k*r0/(k - m*(psi**2 - w1**2))
    return psi, r

def jac(zeta, mu, k, cn=0.0):
    psi, r = steady(zeta, mu, k); a = 2*zeta*w1
    K = k/m - (psi**2 - w1**2)              # = k r0/(m r)
    J = np.array([[0, 1, 0],
                  [-K, -a - cn/m, 2*r*psi],
                  [mu*K/r, mu*cn/(m*r) - 2*psi/r, -a]])
    return J, psi, r, K

def charpoly(zeta, mu, k, cn=0.0):
    """closed form: s^3 + (2a+cn/m) s^2 + (a(a+cn/m) + 4 psi^2 - 2 mu psi cn/m + K) s + K (a - 2 mu psi)"""
    psi, r = steady(zeta, mu, k); a = 2*zeta*w1; g = cn/m
    return np.array([1, 2*a+g, a*(a+g) + 4*psi**2 - 2*mu*psi*g + K_of(psi, k), K_of(psi, k)*(a-2*mu*psi)])

def K_of(psi, k): return k/m - (psi**2 - w1**2)

if __name__ == "__main__":
    print("check closed-form char. poly vs numeric eig (zeta=.0525, mu=.1, k=1e8, cn=1e4):")
    J, *_ = jac(.0525, .1, 1e8, 1e4)
    print("  eig J   :", np.sort_complex(np.linalg.eigvals(J)))
    print("  roots P :", np.sort_complex(np.roots(charpoly(.0525, .1, 1e8, 1e4))))
    for k in (1e8, 1e7):
        print(f"\nk = {k:.0e} N/m   (real root ~ 2 mu psi - c/m = mu (psi^2+w1^2)/psi)")
        print(" zeta   mu   f_a Hz  r mm   eigenvalues (1/s) cn=0           | max Re, cn=1e4 | cn=1e5")
        for zeta in (0.037, 0.0525, 0.068, 0.084):
            for mu in (0.05, 0.08, 0.10, 0.12, 0.15, 0.2):
                J, psi, r, K = jac(zeta, mu, k)
                if K <= 0: print(f" {zeta:.4f} {mu:.2f}  no ring equilibrium (k <= m(psi^2-w1^2))"); continue
                ev = np.linalg.eigvals(J)
                mx = [np.linalg.eigvals(jac(zeta, mu, k, cn)[0]).real.max() for cn in (1e4, 1e5)]
                evs = " ".join(f"{e.real:8.1f}{e.imag:+8.1f}j" for e in sorted(ev, key=lambda e: -e.real))
                print(f" {zeta:.4f} {mu:.2f} {psi/2/np.pi:7.1f} {r*1e3:6.3f}  {evs} | {mx[0]:7.1f} | {mx[1]:7.1f}")
