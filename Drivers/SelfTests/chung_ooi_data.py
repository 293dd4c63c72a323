"""Materials and digitised paper points of Chung & Ooi (2011), tests 1-8, for chung_ooi.py.

Everything here is from the research note docs/verification-sources.md and the stored files it
names (numbers only; no code copied):
  Yade: benchmark scripts Test1-4.py (Angelidakis, Chareyre, Caulk 2023);
  Kratos DEMApplication: DEM_benchmarks.py, benchmark{1..8}DEM.mdpa, paper_data/benchmark4_graph3.dat,
      paper_data/benchmark5_graph1.dat (blocks "Steel", "Polyethylene", "FEM");
  PySPH (D. Adepu): examples/dem/discontinuous_dem/test_chung_paper/*.csv ("Chung data").
A curve is (points [(x, y), ...], the plotted y range of the paper's figure, source).
"""

# E [Pa], nu, rho [kg/m^3] (note, section 2). Single-source values (PySPH only): polyethylene, nylon,
# copper. The Al alloy of test 2 (nu 0.30, rho 2699) differs from that of tests 4, 6-8 (0.33, 2700).
MATERIALS = {
    'glass': (4.8e10, 0.20, 2800.0),
    'limestone': (2.0e10, 0.25, 2500.0),
    'Al alloy (T2)': (7.0e10, 0.30, 2699.0),
    'Mg alloy': (4.0e10, 0.35, 1800.0),
    'Al oxide': (3.8e11, 0.23, 4000.0),
    'cast iron': (1.0e11, 0.25, 7000.0),
    'Al alloy': (7.0e10, 0.33, 2700.0),
    'steel': (2.08e11, 0.30, 7850.0),
    'polyethylene': (1.0e9, 0.40, 1400.0),
    'nylon': (2.5e9, 0.40, 1000.0),
    'copper': (1.2e11, 0.35, 8900.0),
}


def single(value, plotted, source):
    return ([(0.0, value)], plotted, source)


# Test 1: peak force and end of contact of the paper's force-time curves (PySPH chung_test_1_*.csv),
# plotted over [0, 12] kN and [0, 60] us.
T1_PAPER = {
    'glass': dict(force=single(10.72e3, 12e3, 'PySPH chung_test_1_glass.csv'),
                  duration=single(40e-6, 60e-6, 'PySPH chung_test_1_glass.csv')),
    'limestone': dict(force=single(7.16e3, 12e3, 'PySPH chung_test_1_limestone.csv'),
                      duration=single(54.5e-6, 60e-6, 'PySPH chung_test_1_limestone.csv')),
}

# Test 2: the same for the sphere on the plane (PySPH chung_test_2_al.csv, _mg.csv), [0, 12] kN, [0, 1000] us.
T2_PAPER = {
    'Al alloy (T2)': dict(force=single(11.37e3, 12e3, 'PySPH chung_test_2_al.csv'),
                          duration=single(728e-6, 1000e-6, 'PySPH chung_test_2_al.csv')),
    'Mg alloy': dict(force=single(7.20e3, 12e3, 'PySPH chung_test_2_mg.csv'),
                     duration=single(768e-6, 1000e-6, 'PySPH chung_test_2_mg.csv')),
}

# Test 4 against the incident angle (deg). e_t of the Al alloy, |w'| (figure [-800, 0] rad/s) and the
# contact-patch rebound angle, "the same curve for both materials" (figure [-30, 90] deg).
T4_PAPER = {
    'e_t': ([(4.8, 0.898), (9.8, 0.671), (15.2, 0.611), (19.9, 0.606), (24.7, 0.634), (29.5, 0.678),
             (34.6, 0.736), (40.0, 0.782), (49.6, 0.846), (59.7, 0.891), (69.4, 0.932), (79.9, 0.967),
             (84.4, 0.983)], 0.6, 'PySPH chung_test_4_..._tng_restitution_al_alloy.csv'),
    'w': ([(4.8, 21.0), (9.7, 211.0), (14.8, 373.0), (19.9, 506.0), (25.0, 593.0), (29.8, 609.0),
           (34.8, 583.0), (39.7, 541.0), (49.6, 461.0), (59.7, 358.0), (69.5, 245.0), (79.6, 122.0),
           (84.6, 66.0)], 800.0, 'PySPH chung_test_4_..._post_collision_angular_velocity.csv'),
    'rebound': ([(4.9, 3.76), (10.0, -1.56), (14.9, -5.54), (20.0, -7.54), (25.0, -7.54), (29.9, -3.55),
                 (35.0, 3.43), (39.9, 11.57), (49.8, 29.35), (60.0, 47.79), (69.7, 64.58), (79.8, 78.70),
                 (84.8, 84.52)], 120.0, 'Kratos benchmark4_graph3.dat'),
}

# Test 5 against x = V_st/(mu V_cn): y1 = V'st/(mu V'cn) (figure [-4, 6]) from Kratos
# benchmark5_graph1.dat, the paper's DEM curves ("Steel", "Polyethylene") and its FEM curve; and
# y2 = R w'/(mu V_cn) (figure [-6, 0]) from PySPH chung_test_5_normalized_post_collision_ang_vel_*.csv.
_K5 = 'Kratos benchmark5_graph1.dat'
_P5 = 'PySPH chung_test_5_normalized_post_collision_ang_vel_vs_normalized_incident_angle_'
T5_PAPER = {
    'steel y1': ([(0.066, -0.080), (0.332, -0.280), (0.671, -0.493), (1.009, -0.747), (1.335, -1.000),
                  (1.662, -1.267), (2.000, -1.533), (2.350, -1.813), (2.991, -2.440), (3.341, -2.693),
                  (4.006, -2.787), (4.997, -2.000), (6.000, -1.013), (9.988, 3.013), (12.961, 6.013)],
                 10.0, _K5 + ' "Steel"'),
    'polyethylene y1': ([(0.079, -0.080), (0.344, -0.293), (0.671, -0.573), (0.997, -0.880), (1.347, -1.120),
                         (1.674, -1.440), (2.012, -1.760), (2.326, -2.053), (2.991, -2.680), (3.341, -2.947),
                         (3.994, -2.933), (4.997, -2.000), (5.988, -1.000), (10.0, 3.0), (12.961, 6.013)],
                        10.0, _K5 + ' "Polyethylene"'),
    'FEM y1': ([(0.006, -0.027), (0.272, -0.027), (0.586, -0.027), (0.876, -0.080), (1.190, -0.213),
                (1.553, -0.373), (1.915, -0.627), (2.314, -0.947), (2.785, -1.253), (3.317, -1.520),
                (3.970, -1.720), (4.755, -1.707), (5.758, -1.200), (7.124, 0.133), (9.118, 2.147),
                (12.356, 5.427), (12.961, 6.013)], 10.0, _K5 + ' "FEM"'),
    'steel y2': ([(0.057, -0.133), (0.370, -0.452), (0.768, -0.851), (1.024, -1.276), (1.365, -1.662),
                  (1.735, -2.101), (2.019, -2.526), (2.361, -2.978), (3.014, -3.896), (3.327, -4.282),
                  (4.068, -4.840), (4.983, -4.986), (5.956, -4.985), (9.962, -4.956), (17.459, -4.951),
                  (20.005, -4.949)], 6.0, _P5 + 'steel.csv'),
    'polyethylene y2': ([(0.114, -0.146), (0.284, -0.452), (0.625, -0.904), (0.966, -1.330), (1.279, -1.795),
                         (1.678, -2.207), (2.019, -2.673), (2.331, -3.112), (3.042, -4.069), (3.269, -4.495),
                         (3.954, -4.920), (4.983, -4.986), (5.956, -4.985), (9.962, -4.956), (17.459, -4.951),
                         (20.005, -4.949)], 6.0, _P5 + 'polyethylene.csv'),
}

# Test 8 against x = 3.5 mu (1 + e) V_cn / V_st: beta of the Al alloy (figure [-1, 0.6]); the paper's
# two cases agree up to x = 3.13 and part beyond (what distinguishes them is not known); tan(recoil)
# of nylon, case B, against tan(incidence) V_st/V_cn (figure [-2, 8]). PySPH chung_test_8_*.csv.
T8_PAPER = {
    'beta': ([(0.218, -0.821), (0.365, -0.632), (0.548, -0.435), (0.731, -0.235), (0.986, -0.018),
              (1.20, 0.081), (1.52, 0.116), (2.10, 0.067), (2.45, 0.004), (3.13, -0.056)], 1.6,
             'PySPH chung_test_8_tng_coeff_case_a_aa.csv, _case_b_aa.csv'),
    'beta case A': ([(4.5, -0.137), (5.73, -0.172), (7.9, -0.211), (11.9, -0.253), (24.0, -0.323)], 1.6,
                    'PySPH chung_test_8_tng_coeff_case_a_aa.csv'),
    'beta case B': ([(4.5, -0.154), (5.73, -0.161), (7.9, -0.112), (11.9, -0.112), (24.0, -0.102)], 1.6,
                    'PySPH chung_test_8_tng_coeff_case_b_aa.csv'),
    'recoil nylon B': ([(0.024, -0.066), (0.39, 0.17), (1.73, -0.43), (2.76, 1.27), (3.75, 3.28), (5.70, 7.16),
                        (7.06, 9.84)], 10.0, 'PySPH chung_test_8_recoil_case_b_n.csv'),
}


def interpolate(points, x, slack=1e-9):
    """Linear interpolation in a digitised curve; None outside its abscissae."""
    pts = sorted(points)
    if len(pts) == 1:
        return pts[0][1] if abs(x - pts[0][0]) <= slack else None
    if x < pts[0][0] - slack or x > pts[-1][0] + slack:
        return None
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if x <= x1 + slack:
            return y0 + (y1 - y0) * (min(max(x, x0), x1) - x0) / (x1 - x0)
    return pts[-1][1]
