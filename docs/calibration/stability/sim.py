"""Nonlinear 2-DOF Jeffcott rotor + massless elastic ring + Coulomb friction (+ optional
unbalance U*Om^2 e^{i Om t}, optional normal contact damper cn). z = x + i y.
usage: python3 sim.py zeta mu [k=1e8] [U=0.25] [cn=0] [T=1.2] [f1=46.0]"""
import sys, math, numpy as np
from scipy.integrate import solve_ivp
m, r0, R, Om, eps = 38.5, 0.01, 0.19, 2*math.pi*70, 0.01

def run(zeta, mu, k=1e8, U=0.25, cn=0.0, T=1.2, f1=46.0, z0=(0.0, 0.0, 0.0, 0.0)):
    w1 = 2*math.pi*f1; c = 2*zeta*m*w1; k1 = m*w1*w1; Fu = U*Om*Om
    def rhs(t, s):
        x, y, vx, vy = s
        fx = Fu*math.cos(Om*t) - c*vx - k1*x
        fy = Fu*math.sin(Om*t) - c*vy - k1*y
        r = math.hypot(x, y)
        if r > r0:
            nx, ny = x/r, y/r; tx, ty = -ny, nx
            N = k*(r - r0) + cn*(vx*nx + vy*ny)
            if N > 0:
                vrel = Om*R + vx*tx + vy*ty
                T_ = mu*N*vrel/math.sqrt(vrel*vrel + eps*eps)
                fx += -N*nx - T_*tx; fy += -N*ny - T_*ty
        return [vx, vy, fx/m, fy/m]
    def breach(t, s): return math.hypot(s[0], s[1]) - 0.05
    breach.terminal = True
    sol = solve_ivp(rhs, (0, T), list(z0), method="RK45", max_step=1e-4, rtol=1e-7, atol=1e-10,
                    events=breach, dense_output=False)
    return sol

def analyse(sol, T):
    t, x, y = sol.t, sol.y[0], sol.y[1]
    if sol.status == 1:
        return dict(outcome="RUNAWAY", t_breach=float(sol.t_events[0][0]))
    dt = 2e-5; tt = np.arange(T/2, T, dt)
    z = np.interp(tt, t, x) + 1j*np.interp(tt, t, y)
    rr = np.abs(z); n = len(z); w = np.hanning(n)
    Z = np.fft.fft(z*w)/w.sum(); f = np.fft.fftfreq(n, dt)
    A = np.abs(Z); i1 = np.argmin(abs(f - 70)); a1 = A[max(i1-3,0):i1+4].max()
    mask = (f < -5); ib = np.argmax(np.where(mask, A, 0))
    return dict(outcome="bounded" if rr.max() < 0.03 else "large", fa=float(f[ib]), amp_b_mm=float(A[ib]*1e3),
                amp_1x_mm=float(a1*1e3), contact_frac=float((rr > r0).mean()), rmax_mm=float(rr.max()*1e3))

if __name__ == "__main__":
    a = [float(v) for v in sys.argv[1:]]
    zeta, mu = a[0], a[1]
    kw = dict(zip(["k", "U", "cn", "T", "f1"], a[2:]))
    T = kw.get("T", 1.2)
    sol = run(zeta, mu, **kw)
    q = 2*zeta/mu; law = kw.get("f1", 46.0)*(q+math.sqrt(q*q+4))/2
    res = analyse(sol, T)
    print(f"zeta={zeta} mu={mu} mu/zeta={mu/zeta:.2f} {kw} law f_a={law:.1f} Hz ->",
          " ".join(f"{k_}={v:.3g}" if isinstance(v, float) else f"{k_}={v}" for k_, v in res.items()), flush=True)
