#!/usr/bin/env python3
"""Chung & Ooi (2011) benchmark, tests 1 to 8, with the Hertz-Mindlin law.

L. Chung, J.Y. Ooi, "Benchmark tests for verifying discrete element modelling codes at particle
impact level", Granular Matter 13:643-656 (2011). The set-ups, materials and digitised paper points
are those of the research note docs/verification-sources.md (sources: Yade's and Kratos'
benchmark scripts, Kratos' paper_data/*.dat and PySPH's test_chung_paper/*.csv). Runs the verification
drivers ParticleWallImpact and ParticleParticleCollision for every test and material, compares with
the closed forms (Hertz; rigid-body impulse theory in gross sliding) and with the digitised paper
points, prints the table, writes it as JSON (--json) and markdown (--markdown), and exits with 1 when a
check fails its tolerance (2: bad usage or a driver that failed). docs/verification.md explains it.

  Drivers/SelfTests/chung_ooi.py --build build --out out/chung-ooi --markdown out/chung-ooi/table.md
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

from chung_ooi_data import (MATERIALS, T1_PAPER, T2_PAPER, T4_PAPER, T5_PAPER, T8_PAPER, interpolate)

# One table of every tolerance, with why. 'rel': |m - r| <= tol |r|; 'abs': |m - r| <= tol;
# 'range': |m - r| <= tol x (the plotted range of the paper's figure), for digitised points.
TOLERANCES = {
    # Elastic Hertz impacts (tests 1-3) at t_c/100: the step's error on the largest overlap and force
    # is ~1e-4; 0.2 % is tighter than the 0.5-1 % the note suggests, and still 10x the error.
    'hertz': ('rel', 2e-3, 'delta_max, F_max against Hertz closed forms'),
    # The contact's start and end are interpolated between steps; at t_c/100 the error is ~1e-4.
    'duration': ('rel', 2e-3, 't_c against the Hertz closed form'),
    # e = 1: no damping, the rebound speed is the impact speed up to the step's energy error.
    'elastic': ('abs', 1e-3, 'output e = 1 of an undamped contact'),
    # Test 3: without a tension cut-off the LIGGGHTS/EDEM damping gives e_out = e_in exactly (the
    # note, section 3.3; Tests/HertzMindlinTests.cpp); the scheme's damping error is first order,
    # 0.2 % at e = 0.2 with t_c/400.
    'restitution': ('rel', 5e-3, 'output e = input e'),
    # Gross sliding (tests 4, 5, 6, 8) against rigid-body impulse theory for this law (friction
    # mu max(f_n, 0), lever arm R - delta/2; see law_integrals): exact but for the step's error on
    # the impulses (~0.1 % at t_c/100). Angles in degrees, normalised quantities absolute. Rebound
    # angles and recoils divide the closed-form slip by the measured V'cn (test 3 checks e_out).
    'sliding': ('rel', 5e-3, 'e_t, |w\'| in gross sliding'),
    'sliding angle': ('abs', 0.2, 'rebound angle (deg) in gross sliding'),
    'sliding normalised': ('abs', 0.01, 'beta, tan recoil, V\'st/(mu V\'cn), R w\'/(mu Vcn) in gross sliding'),
    # Test 7: equal and opposite spins do not slip; any tangential force is a bug, so the test asks
    # for round-off only (the note's |V't| < 1e-6 m/s, |w' - w|/w < 1e-6).
    'no slip': ('abs', 1e-6, 'V\'t (m/s) of spheres that do not slip'),
    'spin kept': ('rel', 1e-6, 'w\' = w of spheres that do not slip'),
    # Digitised paper curves: 10 % of the figure's plotted range. Kratos' nightly benchmarks pass at a
    # 10 % error; digitising costs 1-2 % of full scale; the microslip regime depends on details of the
    # tangential law that the paper's codes do differently (note, sections 5 and 7).
    'paper': ('range', 0.10, 'digitised paper points'),
}

DRIVER_OPTIONS = ['--normal', 'hertz', '--threads', '1', '--quiet', '--overwrite']
RATIO = {3: 0.0025}  # --time-step-ratio per test, else DEFAULT_RATIO (t_c/400 for test 3's e_out)
DEFAULT_RATIO = 0.01


class DriverFailed(Exception):
    pass


# ---------------------------------------------------------------- closed forms

HERTZ_TIME = 2.0 * 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)  # t_c = 2.94325 delta_max / v


def sphere_mass(radius, density):
    return 4.0 / 3.0 * math.pi * radius ** 3 * density


def pair(mat1, r1, mat2=None, r2=None):
    """E*, R*, m* and m1 of sphere 1 against sphere 2, or a rigid wall (mat2 None)."""
    e1, nu1, rho1 = mat1
    m1 = sphere_mass(r1, rho1)
    if mat2 is None:
        return e1 / (1 - nu1 ** 2), r1, m1, m1
    e2, nu2, rho2 = mat2
    m2 = sphere_mass(r2, rho2)
    es = 1.0 / ((1 - nu1 ** 2) / e1 + (1 - nu2 ** 2) / e2)
    return es, r1 * r2 / (r1 + r2), m1 * m2 / (m1 + m2), m1


def hertz(es, rs, ms, speed):
    """Largest overlap, largest force and duration of an undamped Hertz impact (Johnson 1985)."""
    dmax = (15.0 * ms * speed ** 2 / (16.0 * es * math.sqrt(rs))) ** 0.4
    return dmax, 4.0 / 3.0 * es * math.sqrt(rs) * dmax ** 1.5, HERTZ_TIME * dmax / speed


_LAW = {}


def law_integrals(e):
    """kappa = int max(f_n, 0) dt / int f_n dt and q = <delta>_f / delta_max of the damped Hertz impact.

    Rigid-body theory takes the friction impulse as mu J_n with J_n = m (1 + e) v_n. This law's friction
    acts on max(f_n, 0) only, and the dashpot's pull at the end of a damped contact (no tension cut-off)
    takes from J_n, so a contact sliding throughout gets mu kappa J_n (kappa = 1.034 at e = 0.5, 1 at
    e = 1); and its lever arm is R - delta/2, on average R - q delta_max/2. Integrated (RK4) in the units
    of Species/HertzCollision.cpp: m* = 1, 4/3 E* sqrt(R*) = 1, v = 1, f = x^1.5 + c x^0.25 x'."""
    if e in _LAW:
        return _LAW[e]
    l = math.log(e) if e < 1 else 0.0
    c = 2.0 * math.sqrt(5.0 / 6.0) * (-l / math.sqrt(l * l + math.pi ** 2)) * math.sqrt(1.5)
    force = lambda x, v: max(x, 0.0) ** 1.5 + c * max(x, 0.0) ** 0.25 * v
    x, v, h = 0.0, 1.0, 1e-3
    total = pressing = lever = 0.0
    f0 = 0.0
    while True:
        a1 = -force(x, v)
        a2 = -force(x + 0.5 * h * v, v + 0.5 * h * a1)
        a3 = -force(x + 0.5 * h * v + 0.25 * h * h * a1, v + 0.5 * h * a2)
        a4 = -force(x + h * v + 0.5 * h * h * a2, v + h * a3)
        xn, vn = x + h * (v + h * (a1 + a2 + a3) / 6.0), v + h * (a1 + 2 * a2 + 2 * a3 + a4) / 6.0
        if xn < 0.0:
            break
        f1 = force(xn, vn)
        total += 0.5 * h * (f0 + f1)
        pressing += 0.5 * h * (max(f0, 0.0) + max(f1, 0.0))
        lever += 0.5 * h * (x * max(f0, 0.0) + xn * max(f1, 0.0))
        x, v, f0 = xn, vn, f1
    _LAW[e] = (pressing / total, lever / pressing / 1.25 ** 0.4)
    return _LAW[e]


def sliding_change(mu, e, vn, radius, dmax, mass_ratio=1.0):
    """Gross sliding throughout: the centre's tangential speed change P, the spin's R dw, and the slip's."""
    kappa, q = law_integrals(e)
    arm = (radius - 0.5 * q * dmax) / radius
    p = mu * kappa * mass_ratio * (1 + e) * vn
    return p, 2.5 * arm * p, p * (1 + 2.5 * arm)


# ---------------------------------------------------------------- runs and rows

class Verification:
    def __init__(self, args):
        self.args = args
        self.rows = []
        self.runs = 0
        self.failures = []

    def run(self, test, driver, name, options, t_max):
        out = os.path.join(self.args.out, name)
        ratio = RATIO.get(test, DEFAULT_RATIO)
        cmd = [os.path.join(self.args.build, 'Drivers', 'SelfTests', driver)] + DRIVER_OPTIONS + [
            '--out', out, '--time-step-ratio', repr(ratio), '--time-max', repr(t_max)]
        for key, value in options.items():
            cmd += ['--' + key, repr(float(value))]
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        self.runs += 1
        if proc.returncode != 0:
            raise DriverFailed('%s exited with %d: %s' % (' '.join(cmd), proc.returncode, proc.stderr.strip()))
        with open(os.path.join(out, 'summary.json')) as f:
            s = json.load(f)
        if not s.get('collided') or s.get('captured'):
            raise DriverFailed('%s: no complete collision (collided %s, captured %s)' % (
                ' '.join(cmd), s.get('collided'), s.get('captured')))
        return s

    def row(self, test, material, point, quantity, measured, reference, source, tol_key, scale=None,
            checked=True, paper_line=None):
        kind, value, _ = TOLERANCES[tol_key]
        tol = value * (abs(reference) if kind == 'rel' else scale if kind == 'range' else 1.0)
        if measured is None or not math.isfinite(measured):  # a driver's null: fails any check
            measured = None
        ok = (measured is not None and abs(measured - reference) <= tol) if checked else None
        r = dict(test=test, material=material, point=point, quantity=quantity, measured=measured,
                 reference=reference, source=source, tolerance=tol, tolerance_key=tol_key, ok=ok)
        if paper_line is not None:
            r['rigid_body_paper_line'] = paper_line
        self.rows.append(r)

    def paper(self, test, material, point, quantity, measured, curve, x, checked=True):
        """A row against a digitised curve (points, plotted range, source), if x lies within it."""
        points, plotted, source = curve
        y = interpolate(points, x)
        if y is not None:
            self.row(test, material, point, quantity, measured, y,
                     'paper, digitised (%s)' % source + ('' if checked else '; not checked'), 'paper',
                     scale=plotted, checked=checked)


def gap_time(radius, vn, tc):
    """--time-max: the drivers start 1 % of R* apart; the run ends once the pair has separated."""
    return 3.0 * (0.01 * radius / vn + tc) + 1e-9


def test1(v, quick):
    for name in ('glass', 'limestone'):  # two identical spheres at +-10 m/s: 20 m/s relative, sphere 2 at rest
        mat, r = MATERIALS[name], 0.01
        dmax, fmax, tc = hertz(*pair(mat, r, mat, r)[:3], 20.0)
        s = v.run(1, 'ParticleParticleCollision', 'T1-' + name, dict(
            radius=r, speed=20.0, restitution=1.0, **{'youngs-modulus': mat[0], 'poisson-ratio': mat[1],
                                                       'density': mat[2]}), gap_time(r / 2, 20, tc))
        closed_forms_elastic(v, 1, name, '2 x 10 m/s', s, dmax, fmax, tc)
        v.paper(1, name, '2 x 10 m/s', 'F_max (N)', s['max_normal_force'], T1_PAPER[name]['force'], 0.0)
        v.paper(1, name, '2 x 10 m/s', 't_c (s)', s['contact_duration'], T1_PAPER[name]['duration'], 0.0)


def closed_forms_elastic(v, test, name, point, s, dmax, fmax, tc):
    v.row(test, name, point, 'delta_max (m)', s['max_overlap'], dmax, 'closed form (Hertz)', 'hertz')
    v.row(test, name, point, 'F_max (N)', s['max_normal_force'], fmax, 'closed form (Hertz)', 'hertz')
    v.row(test, name, point, 't_c (s)', s['contact_duration'], tc, 'closed form (Hertz)', 'duration')
    v.row(test, name, point, 'e', s['restitution_normal'], 1.0, 'closed form (elastic)', 'elastic')


def wall_impact(v, test, name, mat, r, vn, vt=0.0, spin=0.0, mu=0.0, e=1.0):
    angle = math.degrees(math.atan2(vt, vn))
    tc = hertz(*pair(mat, r)[:3], vn)[2]
    options = {'radius': r, 'speed': math.hypot(vn, vt), 'angle': angle, 'spin': spin, 'mu-s': mu,
               'restitution': e, 'youngs-modulus': mat[0], 'poisson-ratio': mat[1], 'density': mat[2]}
    return v.run(test, 'ParticleWallImpact', name, options, gap_time(r, vn, tc))


def test2(v, quick):
    for name in ('Al alloy (T2)', 'Mg alloy'):
        mat, r = MATERIALS[name], 0.1
        dmax, fmax, tc = hertz(*pair(mat, r)[:3], 0.2)
        s = wall_impact(v, 2, 'T2-' + name.split()[0], mat, r, 0.2)
        closed_forms_elastic(v, 2, name, '0.2 m/s', s, dmax, fmax, tc)
        v.paper(2, name, '0.2 m/s', 'F_max (N)', s['max_normal_force'], T2_PAPER[name]['force'], 0.0)
        v.paper(2, name, '0.2 m/s', 't_c (s)', s['contact_duration'], T2_PAPER[name]['duration'], 0.0)


def test3(v, quick):
    for name in ('Al oxide', 'cast iron'):
        mat, r = MATERIALS[name], 2.5e-3
        for e in ((0.2, 0.6, 1.0) if quick else (0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)):
            s = wall_impact(v, 3, 'T3-%s-e%g' % (name.replace(' ', '_'), e), mat, r, 3.9, e=e)
            if e == 1.0:
                closed_forms_elastic(v, 3, name, 'e_in = 1', s, *hertz(*pair(mat, r)[:3], 3.9))
            else:
                v.row(3, name, 'e_in = %g' % e, 'e_out', s['restitution_normal'], e, 'closed form (e_out = e_in)',
                      'restitution')


def slip_after(s, radius):
    """Velocity of the sphere's lowest point relative to the partner after impact (x), and v_n'."""
    return s['velocity_tangential_after'] - s['rebound_spin'] * radius, s['velocity_normal_after']


def test4(v, quick):
    mu, e, speed, r = 0.092, 0.98, 3.9, 2.5e-3
    angles = (10, 20, 45, 75) if quick else (5, 10, 15, 20, 25, 30, 35, 45, 55, 65, 75, 85)
    for name in ('Al oxide', 'Al alloy'):
        mat = MATERIALS[name]
        for theta in angles:
            vn, vt = speed * math.cos(math.radians(theta)), speed * math.sin(math.radians(theta))
            s = wall_impact(v, 4, 'T4-%s-%g' % (name.replace(' ', '_'), theta), mat, r, vn, vt, mu=mu, e=e)
            slip, vn_after = slip_after(s, r)
            et, w, rebound = s['restitution_tangential'], abs(s['rebound_spin']), math.degrees(math.atan2(slip, vn_after))
            point = 'theta = %g deg' % theta
            if math.tan(math.radians(theta)) >= 3.5 * mu * (1 + e):  # gross sliding throughout
                p, rdw, dslip = sliding_change(mu, e, vn, r, hertz(*pair(mat, r)[:3], vn)[0])
                p0 = mu * (1 + e) * vn
                law = 'closed form (gross sliding)'
                v.row(4, name, point, 'e_t', et, 1 - p / vt, law, 'sliding', paper_line=1 - p0 / vt)
                v.row(4, name, point, "|w'| (rad/s)", w, rdw / r, law, 'sliding', paper_line=2.5 * p0 / r)
                v.row(4, name, point, "theta' (deg)", rebound, math.degrees(math.atan2(vt - dslip, vn_after)),
                      law, 'sliding angle', paper_line=math.degrees(math.atan((vt - 3.5 * p0) / (e * vn))))
            if name == 'Al alloy':
                v.paper(4, name, point, 'e_t', et, T4_PAPER['e_t'], theta)
            v.paper(4, name, point, "|w'| (rad/s)", w, T4_PAPER['w'], theta)
            v.paper(4, name, point, "theta' (deg)", rebound, T4_PAPER['rebound'], theta)


def test5(v, quick):
    mu, e, vn, r = 0.3, 1.0, 5.0, 1e-5
    xs = (2, 4, 10, 20) if quick else (0.5, 1, 2, 3, 4, 5, 6, 8, 10, 13, 20)
    for name in ('steel', 'polyethylene'):
        mat = MATERIALS[name]
        for x in xs:  # x = V_st / (mu V_cn), V_st = v_t (no spin)
            vt = x * mu * vn
            s = wall_impact(v, 5, 'T5-%s-%g' % (name, x), mat, r, vn, vt, mu=mu, e=e)
            slip, vn_after = slip_after(s, r)
            y1, y2 = slip / (mu * vn_after), -r * s['rebound_spin'] / (mu * vn)  # y2 in the paper's sign
            point = 'x = %g' % x
            if x >= 3.5 * (1 + e):
                p, rdw, dslip = sliding_change(mu, e, vn, r, hertz(*pair(mat, r)[:3], vn)[0])
                law = 'closed form (gross sliding)'
                v.row(5, name, point, "V'st/(mu V'cn)", y1, (vt - dslip) / (mu * vn_after), law, 'sliding normalised',
                      paper_line=(x - 3.5 * (1 + e)) / e)
                v.row(5, name, point, "R w'/(mu Vcn)", y2, -rdw / (mu * vn), law, 'sliding normalised',
                      paper_line=-2.5 * (1 + e))
            v.paper(5, name, point, "V'st/(mu V'cn)", y1, T5_PAPER['FEM y1'], x)
            # the paper's DEM curves in microslip disagree with its own test 4 (docs/verification.md)
            v.paper(5, name, point, "V'st/(mu V'cn)", y1, T5_PAPER[name + ' y1'], x, checked=x >= 3.5 * (1 + e))
            v.paper(5, name, point, "R w'/(mu Vcn)", y2, T5_PAPER[name + ' y2'], x, checked=x >= 3.5 * (1 + e))


def backspin_rows(v, test, name, point, x, s, mu, e, vn, r, dmax, mass_ratio=1.0):
    """Tests 6 and 8: beta = -V'st/V_st and tan(recoil) = V'st/V'cn for an incoming slip V_st."""
    vst = 3.5 * mu * (1 + e) * vn / x
    slip, vn_after = slip_after(s, r)
    beta, recoil = -slip / vst, slip / vn_after
    if x <= 0.9:  # gross sliding throughout (rigid-body theory: x < 1)
        p, rdw, dslip = sliding_change(mu, e, vn, r, dmax, mass_ratio)
        law = 'closed form (gross sliding)'
        v.row(test, name, point, 'beta', beta, -(vst - dslip) / vst, law, 'sliding normalised', paper_line=-1 + x)
        v.row(test, name, point, 'tan recoil', recoil, (vst - dslip) / vn_after, law, 'sliding normalised',
              paper_line=(vst / vn - 3.5 * mu * (1 + e)) / e)
    else:
        v.row(test, name, point, 'beta', beta, 0.0, 'rigid-body rolling (no elastic closed form); not checked',
              'sliding normalised', checked=False)
    return beta, recoil, vst


def test6(v, quick):
    mu, e, vn, r = 0.4, 0.5, 0.2, 0.1
    xs = (0.4, 0.8, 2) if quick else (0.2, 0.4, 0.6, 0.8, 0.9, 1.2, 1.5, 2, 3, 5, 10, 20)
    for name in ('Al alloy', 'nylon'):
        mat = MATERIALS[name]
        dmax = hertz(*pair(mat, r)[:3], vn)[0]
        for x in xs:  # x = 3.5 mu (1 + e) V_cn / V_st, spin only: w = -V_st / R
            vst = 3.5 * mu * (1 + e) * vn / x
            s = wall_impact(v, 6, 'T6-%s-%g' % (name.replace(' ', '_'), x), mat, r, vn, spin=-vst / r, mu=mu, e=e)
            backspin_rows(v, 6, name, 'x = %g' % x, x, s, mu, e, vn, r, dmax)


def test7(v, quick):
    mu, e, vn, r = 0.4, 0.5, 0.2, 0.1
    angles = (0, 45, 85) if quick else (0, 10, 20, 30, 40, 50, 60, 70, 80, 85)
    for name in ('Al alloy', 'copper'):
        mat = MATERIALS[name]
        tc = hertz(*pair(mat, r, mat, r)[:3], 2 * vn)[2]
        for theta in angles:  # +-0.2 m/s (0.4 relative), w1 = +w, w2 = -w about y: no slip
            w = vn * math.tan(math.radians(theta)) / r
            s = v.run(7, 'ParticleParticleCollision', 'T7-%s-%g' % (name.replace(' ', '_'), theta), {
                'radius': r, 'speed': 2 * vn, 'spin': w, 'spin2': -w, 'mu-s': mu, 'restitution': e,
                'youngs-modulus': mat[0], 'poisson-ratio': mat[1], 'density': mat[2]}, gap_time(r / 2, 2 * vn, tc))
            point = 'w = %.3g rad/s' % w
            # sphere 1 in the centre-of-mass frame: half the relative velocity
            v.row(7, name, point, "V't (m/s)", 0.5 * s['velocity_tangential_after'], 0.0, 'closed form (no slip)',
                  'no slip')
            if w > 0:
                v.row(7, name, point, "w' (rad/s)", s['rebound_spin'], w, 'closed form (no slip)', 'spin kept')


def test8(v, quick):
    mu, e, vn, r1, r2 = 0.4, 0.5, 0.2, 0.1, 0.5
    for name in ('Al alloy', 'nylon'):
        mat = MATERIALS[name]
        big = (1000 * mat[0], mat[1], 1000 * mat[2])  # sphere 2: 1000x stiffer and denser (Kratos, PySPH)
        es, rs, ms, m1 = pair(mat, r1, big, r2)
        dmax, _, tc = hertz(es, rs, ms, vn)
        if name == 'Al alloy':
            xs = (0.365, 0.731, 1.52, 2.45) if quick else (0.218, 0.365, 0.548, 0.731, 0.986, 1.2, 1.52, 2.1,
                                                          2.45, 3.13, 5.73, 24)
        else:  # at the digitised recoil points of nylon (tan(incidence) 7.06, 5.70, 3.75, 2.76, 1.73), and more
            tans = (5.70, 2.76) if quick else (7.06, 5.70, 3.75, 2.76, 1.73)
            xs = tuple(3.5 * mu * (1 + e) / t for t in tans) + (() if quick else (1.52, 2.1, 3.13, 5.73, 24))
        for x in xs:
            vst = 3.5 * mu * (1 + e) * vn / x
            s = v.run(8, 'ParticleParticleCollision', 'T8-%s-%g' % (name.replace(' ', '_'), x), {
                'radius': r1, 'radius2': r2, 'density2': big[2], 'youngs-modulus2': big[0], 'speed': vn,
                'spin': -vst / r1, 'mu-s': mu, 'restitution': e, 'youngs-modulus': mat[0],
                'poisson-ratio': mat[1], 'density': mat[2]}, gap_time(rs, vn, tc))
            point = 'x = %.4g' % x
            beta, recoil, _ = backspin_rows(v, 8, name, point, x, s, mu, e, vn, r1, dmax, ms / m1)
            if name == 'Al alloy':
                v.paper(8, name, point, 'beta', beta, T8_PAPER['beta'], x)
                for case in ('A', 'B'):  # what distinguishes the paper's cases is not known (note, 3.8)
                    v.paper(8, name, point, 'beta', beta, T8_PAPER['beta case ' + case], x, checked=False)
            else:
                v.paper(8, name, point, 'tan recoil', recoil, T8_PAPER['recoil nylon B'], vst / vn, checked=x <= 0.9)


TESTS = {1: test1, 2: test2, 3: test3, 4: test4, 5: test5, 6: test6, 7: test7, 8: test8}


# ---------------------------------------------------------------- report

def fmt(x):
    return '%.6g' % x if isinstance(x, float) else 'null' if x is None else str(x)


def cells_line(cells, markdown):
    return '| ' + ' | '.join(c.replace('|', '\\|') for c in cells) + ' |' if markdown else '  '.join(cells)


def status(r):
    return 'info' if r['ok'] is None else 'ok' if r['ok'] else 'FAIL'


def summary(rows):
    """Per test, quantity and source: points, largest |deviation|, tolerance, worst deviation/tolerance."""
    groups = {}
    for r in rows:
        key = (r['test'], r['quantity'], r['source'])
        g = groups.setdefault(key, dict(test=r['test'], quantity=r['quantity'], source=r['source'], points=0,
                                        max_deviation=0.0, worst=None, failed=0, checked=r['ok'] is not None))
        g['points'] += 1
        d = math.inf if r['measured'] is None else abs(r['measured'] - r['reference'])
        g['max_deviation'] = max(g['max_deviation'], d)
        if r['ok'] is not None:
            share = d / r['tolerance'] if r['tolerance'] > 0 else (0.0 if d == 0 else math.inf)
            if g['worst'] is None or share > g['worst'][0]:
                g['worst'] = (share, r['material'], r['point'], r['measured'], r['reference'], r['tolerance'])
            g['failed'] += not r['ok']
    return list(groups.values())


def table_lines(rows, markdown):
    head = ['test', 'material', 'point', 'quantity', 'measured', 'reference', 'source', 'tolerance', 'result']
    lines = []
    if markdown:
        lines += ['| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)]
    for r in rows:
        cells = [str(r['test']), r['material'], r['point'], r['quantity'], fmt(r['measured']), fmt(r['reference']),
                 r['source'], fmt(r['tolerance']), status(r)]
        lines.append(cells_line(cells, markdown))
    return lines


def summary_lines(groups, markdown):
    head = ['test', 'quantity', 'reference', 'points', 'worst point: measured / reference (tolerance)',
            'worst/tol', 'result']
    lines = ['| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)] if markdown else []
    for g in groups:
        if g['worst'] is not None:
            share, mat, point, m, ref, tol = g['worst']
            worst = '%s, %s: %s / %s (%s)' % (mat, point, fmt(m), fmt(ref), fmt(tol))
            result = 'FAIL (%d)' % g['failed'] if g['failed'] else 'ok'
            share = '%.2f' % share
        else:
            worst, share, result = 'largest deviation %s' % fmt(g['max_deviation']), '-', 'not checked'
        cells = [str(g['test']), g['quantity'], g['source'], str(g['points']), worst, share, result]
        lines.append(cells_line(cells, markdown))
    return lines


def finite(x):
    """JSON has no NaN or infinity: null instead."""
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: finite(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [finite(v) for v in x]
    return x


def main(argv=None):
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--build', default=os.path.join(root, 'build'), help='build folder holding Drivers/SelfTests')
    ap.add_argument('--out', default=os.path.join(root, 'out', 'chung-ooi'), help='folder for the runs and tables')
    ap.add_argument('--quick', action='store_true', help='fewer points per sweep (the test suite)')
    ap.add_argument('--tests', default='1,2,3,4,5,6,7,8', help='comma-separated test numbers')
    ap.add_argument('--markdown', help='write the tables as markdown to this file')
    ap.add_argument('--json', help='write the results as JSON to this file (default OUT/chung_ooi.json)')
    args = ap.parse_args(argv)
    try:
        tests = [int(t) for t in args.tests.split(',')]
        if not tests or any(t not in TESTS for t in tests):
            raise ValueError
    except ValueError:
        ap.error('--tests: %r; allowed: numbers 1 to 8, comma-separated' % args.tests)
    for d in ('ParticleWallImpact', 'ParticleParticleCollision'):
        if not os.access(os.path.join(args.build, 'Drivers', 'SelfTests', d), os.X_OK):
            ap.error('--build: no driver %s in %s/Drivers/SelfTests (build first: scripts/build.sh)' % (d, args.build))
    os.makedirs(args.out, exist_ok=True)
    v = Verification(args)
    start = time.time()
    for t in tests:
        try:
            TESTS[t](v, args.quick)
        except DriverFailed as err:
            v.failures.append('test %d: %s' % (t, err))
            print('chung_ooi: test %d: %s' % (t, err), file=sys.stderr)
    seconds = time.time() - start
    groups = summary(v.rows)
    failed = [r for r in v.rows if r['ok'] is False]
    print('\n'.join(table_lines(v.rows, False)))
    print('\nsummary (worst point of each test, quantity and reference):')
    print('\n'.join(summary_lines(groups, False)))
    verdict = '%d runs in %.1f s; %d of %d checks failed%s' % (
        v.runs, seconds, len(failed), sum(r['ok'] is not None for r in v.rows),
        '; %d tests could not run' % len(v.failures) if v.failures else '')
    print('chung_ooi: ' + verdict)
    result = dict(paper='Chung & Ooi (2011), Granular Matter 13:643-656', quick=args.quick, tests=tests,
                  runs=v.runs, wall_seconds=seconds, failed_checks=len(failed), driver_failures=v.failures,
                  tolerances={k: dict(kind=t[0], value=t[1], applies_to=t[2]) for k, t in TOLERANCES.items()},
                  summary=[dict(g, worst=list(g['worst']) if g['worst'] else None) for g in groups], rows=v.rows)
    with open(args.json or os.path.join(args.out, 'chung_ooi.json'), 'w') as f:
        json.dump(finite(result), f, indent=1, allow_nan=False)
    if args.markdown:
        with open(args.markdown, 'w') as f:
            f.write('# Chung & Ooi (2011), tests %s%s\n\n%s\n\n## Summary\n\n%s\n\n## Every point\n\n%s\n' % (
                ','.join(map(str, tests)), ' (--quick)' if args.quick else '', verdict,
                '\n'.join(summary_lines(groups, True)), '\n'.join(table_lines(v.rows, True))))
    return 2 if v.failures else 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
