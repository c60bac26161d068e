#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Rotor authority of one NPS campaign draw (docs/PAPARAZZI.md section 12.1).

The JSBSim model simple_ardrone2.xml has four rotors at (+-a, +-a),
a = 4.87 in, each giving up to T_MAX = 0.35 lbf times its efficiency e_i,
and a yaw couple of 0.1 m times its force (NE and SW one sign, SE and NW the
other). At trimmed hover (no acceleration, no rotation) the four forces
F_i must carry the weight W = m g, put no moment about the CG c and no
yaw couple: four linear equations in four unknowns, one solution,

    F_i = W / 4 (1 + (c_x X_i + c_y Y_i) / a)        (X_i, Y_i = +-1)

(the rows 1, X, Y and the yaw signs are orthogonal), and rotor i's command
u_i = F_i / (e_i T_MAX). A draw is physically feasible when every u_i <= 1:
no controller can hold it otherwise (the yaw equation leaves no freedom).
The campaign bounds its draws to HOVER_U_MAX of that: the most loaded rotor
at trimmed hover, after any rotor loss, at most 0.9 of its full command
(the remaining 10 % is for the attitude steps and gusts; a 15 deg bank
with the altitude held needs 1 / cos 15 = 1.035 times the thrust).
"""
import math

ARM_XY_M = 4.87 * 0.0254           # rotor position on each body axis (m)
T_MAX_N = 0.35 * 4.4482216152605   # thrust of one rotor at command 1 (N)
G = 9.81
MASS_KG = 0.4                      # emptywt of simple_ardrone2.xml
HOVER_U_MAX = 0.9                  # the campaign's bound on the most loaded rotor at hover
# (X, Y) sign of each rotor in JSBSim's structural frame (x aft, y right), as in the
# model: ne (-, +), se (+, +), sw (+, -), nw (-, -); the order of nps_campaign.ROTORS
ROTOR_SIGNS = ((-1, 1), (1, 1), (1, -1), (-1, -1))


def hover_commands(cg_x, cg_y, mass_kg, eff):
    """Command of each rotor at trimmed hover with the CG at (cg_x, cg_y) m (structural frame)."""
    w = mass_kg * G
    return [w / 4.0 * (1.0 + (cg_x * sx + cg_y * sy) / ARM_XY_M) / (e * T_MAX_N)
            for (sx, sy), e in zip(ROTOR_SIGNS, eff)]


def cg_limit(angle, mass_kg, eff, u_max=1.0):
    """Largest CG offset (m) in direction angle (structural frame) with every hover command <= u_max.

    0 when even the centred CG needs more than u_max of a rotor; inf when no rotor limits it
    (not the case with four rotors around the CG).
    """
    w = mass_kg * G
    lim = math.inf
    for (sx, sy), e in zip(ROTOR_SIGNS, eff):
        h = 4.0 * e * T_MAX_N * u_max / w - 1.0     # rotor i's headroom over its centred share
        if h < 0.0:
            return 0.0
        d = math.cos(angle) * sx + math.sin(angle) * sy
        if d > 1e-12:
            lim = min(lim, ARM_XY_M * h / d)
    return lim


def min_loss_eff(mass_kg, eff_i, u_max=HOVER_U_MAX):
    """Smallest loss factor of a rotor of efficiency eff_i that still hovers (centred CG) within u_max."""
    return mass_kg * G / (4.0 * eff_i * T_MAX_N * u_max)
