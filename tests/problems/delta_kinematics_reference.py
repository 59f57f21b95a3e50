"""Reference values for tests/problems/delta_robot_test.cc, by an independent method.

Root finding (scipy) on the loop-closure equations |P + P_i - A_i(theta_i)| = l, written
directly from Williams' geometry: no E, F, G coefficients, no closed form.
Run: /usr/bin/python3 tests/problems/delta_kinematics_reference.py
"""
import numpy as np
from scipy.optimize import brentq, fsolve

S3 = np.sqrt(3.0)
LEGS = [np.array([0.0, -1.0, 0.0]), np.array([S3 / 2, 0.5, 0.0]), np.array([-S3 / 2, 0.5, 0.0])]


def knee(base_side, arm, leg, theta):
    return S3 / 6 * base_side * leg + arm * (np.cos(theta) * leg - np.array([0.0, 0.0, np.sin(theta)]))


def inverse(base_side, platform_side, arm, forearm, p):
    angles = []
    for leg in LEGS:
        def closure(theta):
            return np.linalg.norm(p + S3 / 3 * platform_side * leg - knee(base_side, arm, leg, theta)) - forearm
        angles.append(np.degrees(brentq(closure, -np.pi / 2, np.pi / 2, xtol=1e-15)))  # knee out
    return angles


def forward(base_side, platform_side, arm, forearm, degrees):
    theta = np.radians(degrees)

    def closure(p):
        return [np.linalg.norm(p + S3 / 3 * platform_side * leg - knee(base_side, arm, leg, t)) - forearm
                for leg, t in zip(LEGS, theta)]
    return list(fsolve(closure, [0.0, 0.0, -(arm + forearm)], xtol=1e-13))


IRB340 = (567.0, 76.0, 524.0, 1244.0)
OURS = (400.0, 100.0, 300.0, 700.0)
for label, robot, p in [("IRB 340 IK (0, 0, -900)", IRB340, (0, 0, -900)),
                        ("IRB 340 IK (300, -500, -1100)", IRB340, (300, -500, -1100)),
                        ("ours IK (250, 250, -500)", OURS, (250, 250, -500)),
                        ("ours IK (-270, -270, -450)", OURS, (-270, -270, -450))]:
    print(label, [repr(float(v)) for v in inverse(*robot, np.array(p, dtype=float))])
print("IRB 340 FK (10, 20, 30) deg", [repr(float(v)) for v in forward(*IRB340, [10.0, 20.0, 30.0])])
