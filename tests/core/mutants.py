#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""Mutation check of the core unit tests (developer tool, not run by CTest).

Copies sw/airborne/modules/stabilization to a temporary directory, applies
one hand-written mutant at a time (a sign flip, a dropped term, an off-by-one,
the paper's typos, a priority swap in the mixer...), builds the core with
tests/core against it and runs `ctest -LE slow`. Every mutant must be
KILLED (some core_* test fails). A mutant whose source text is no longer in
the core is reported NOT APPLIED (the core changed: update the list).

Usage: tests/core/mutants.py [index ...]     (default: all mutants; 50.. are the observer's,
       67.. the incremental laws')
       MUTANTS_TESTS=core_incr MUTANTS_JOBS=2 tests/core/mutants.py 67 68   (a subset of the tests)
"""

import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SRC = os.path.join(ROOT, "sw", "airborne", "modules", "stabilization")

PROJECT = """cmake_minimum_required(VERSION 3.16)
project(smc_mutants LANGUAGES C CXX)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 14)
add_compile_options("$<$<COMPILE_LANGUAGE:C>:-Wall;-Wextra;-Wshadow;-Wdouble-promotion>")
enable_testing()
add_subdirectory(${CORE} smc)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)
# the unit-test runner of tests/CMakeLists.txt (test_main.h, on check)
add_library(smc_test_main INTERFACE)
target_include_directories(smc_test_main INTERFACE ${TESTS}/..)
target_link_libraries(smc_test_main INTERFACE PkgConfig::CHECK m)
add_subdirectory(${TESTS} core)
"""

M=[
 ("law: Jr sign of the paper", "smc_inversion.h", "- jr_omr * xdot[1]", "+ jr_omr * xdot[1]"),
 ("law: Jx' without m c^2", "smc_inversion.c", "const float jx = m->Jxx + mc2;", "const float jx = m->Jxx;"),
 ("law: Coriolis without m c^2", "smc_inversion.c", "(m->Jzz - m->Jyy - mc2)", "(m->Jzz - m->Jyy)"),
 ("law: gravity sign pitch", "smc_inversion.h", "+ mc->mgc * t->stheta", "- mc->mgc * t->stheta"),
 ("law: paper typo k*xddot_d (NTSMC)", "smc_surface.h", "return xddot_d - c->k * (sig_2r", "return c->k * xddot_d - c->k * (sig_2r"),
 ("law: SVNTSMC missing xi in fdot term", "smc_surface.h", "sig_2r + c->xi * fdot * edot + c->mu", "sig_2r + fdot * edot + c->mu"),
 ("law: SVNTSMC_FA switching divided by f", "smc_surface.h", "- c->k * c->mu * sws;", "- (c->k / f) * c->mu * sws;"),
 ("law: SVNTSMC_FA without the fdot term", "smc_surface.h", "(c->k / f) * (sig_2r + c->xi * fdot * edot) -", "(c->k / f) * sig_2r -"),
 ("config: SVNTSMC_FA without slope", "smc_config.h", "return law == SMC_LAW_SVNTSMC || law == SMC_LAW_SVNTSMC_FA || law == SMC_LAW_SVNTSMC_DOB;", "return law == SMC_LAW_SVNTSMC || law == SMC_LAW_SVNTSMC_DOB;"),
 ("law: SVNTSMC k not divided by f", "smc_surface.h", "(c->k / f) * bracket", "c->k * bracket"),
 ("law: SMC lambda on edot dropped", "smc_surface.h", "return xddot_d - c->lambda * edot - c->mu", "return xddot_d - c->mu"),
 ("law: k = beta/(xi alpha)", "smc_surface.c", "c->k = (float)g->alpha / (g->xi * (float)g->beta);", "c->k = (float)g->beta / (g->xi * (float)g->alpha);"),
 ("math: sig pow drops sign", "smc_fmath.h", "*sig_r = (z > 0.0f) ? pr : -pr;", "*sig_r = pr;"),
 ("math: wrap leaves -pi", "smc_math.c", "  if (w <= -SMC_PI) {\n    w += 2.0f * SMC_PI;\n  }", ""),
 ("math: psidot times cos", "smc_math.h", "const float psidot = q_r / t->ctheta;", "const float psidot = q_r * t->ctheta;"),
 ("slope: -inf f0_raw -> 1", "smc_slope.c", "if (!isfinite(f0_raw)) {", "if (isnan(f0_raw)) {"),
 ("slope: t off by one tick", "smc_slope.h", "const float t = (float)s->ticks * dt;", "const float t = (float)(s->ticks + 1u) * dt;"),
 ("slope: fdot * tau_f", "smc_controller.c", "q = (1.0f - th * th) / cfg->gains.tau_f;", "q = (1.0f - th * th) * cfg->gains.tau_f;"),
 ("slope: no clamp to f_min", "smc_slope.c", "return smc_clampf(f0_raw, f_min, f_max);", "return (f0_raw > f_max) ? f_max : f0_raw + 0.0f * f_min;"),
 ("ctrl: hold one tick short", "smc_controller.c", "ctrl->bad_run <= ctrl->cfg.hold_ticks", "ctrl->bad_run < ctrl->cfg.hold_ticks"),
 ("ctrl: clamped sp_dot kept", "smc_controller.c", "      sp_dot[i] = 0.0f;\n      sp_ddot[i] = 0.0f;", "      sp_ddot[i] = 0.0f;"),
 ("ctrl: yaw arming step not wrapped", "smc_controller.c", "      if (i == 2) {\n        step = smc_wrap_pi(step);\n      }", ""),
 ("ctrl: no re-arm after bad input", "smc_controller.c", "  ctrl->arm_mask = SMC_ARM_ALL; /* the state may have jumped: re-arm on recovery */", ""),
 ("ctrl: yaw error not wrapped", "smc_controller.c", "o->e[2] = smc_wrap_pi(smc_wrap_pi(in->att[2]) - o->sp[2]);", "o->e[2] = smc_wrap_pi(in->att[2]) - o->sp[2];"),
 ("ctrl: set_law does not re-arm", "smc_controller.c", "  ctrl->arm_mask = SMC_ARM_ALL; /* bumpless: the new law starts from the current state */", ""),
 ("ctrl: TORQUE_LIMIT flag not set", "smc_controller.c", "      status |= SMC_STATUS_TORQUE_LIMIT;", ""),
 ("ctrl: omr not validated", "smc_controller.c", "    l->omr_max,                                       /* omr */", "    FLT_MAX, /* omr */"),
 ("ctrl: counter not incremented", "smc_controller.c", "    ctrl->bad_input_count++;", ""),
 ("ctrl: arm threshold >=2x", "smc_controller.c", "fabsf(step) > cfg->arm_threshold", "fabsf(step) > 2.0f * cfg->arm_threshold"),
 ("ctrl: omr ignored in torques", "smc_controller.c", "smc_model_torques_inline(&ctrl->model_c, &trig, xdot, in->omr, v, o->u);", "smc_model_torques_inline(&ctrl->model_c, &trig, xdot, 0.0f, v, o->u);"),
 ("ctrl: refused set_gains still re-arms", "smc_controller.c", "    return err; /* refused whole: the gains in force stay (spec 6) */", "    ctrl->arm_mask = SMC_ARM_ALL; return err;"),
 ("mixer: testbed collective off by T_min", "smc_mixer.c", "const float lo = c->T_min - ub_min;", "const float lo = - ub_min;"),
 ("mixer: rp reduced before yaw", "smc_mixer.c", "    *yaw_scale = 0.0f;\n    *rp_scale = room / rp_spread;", "    *yaw_scale = 1.0f;\n    *rp_scale = room / rp_spread;"),
 ("mixer: yaw scale halved", "smc_mixer.c", "    *yaw_scale = smc_yaw_room(rp, y, room);", "    *yaw_scale = 0.5f * smc_yaw_room(rp, y, room);"),
 ("mixer: rotor 4 roll sign", "smc_mixer.c", "  rp[3] = a * tau[0] + a * tau[1];", "  rp[3] = -a * tau[0] + a * tau[1];"),
 ("mixer: omr sign", "smc_mixer.c", "out->omr = omega[0] - omega[1] + omega[2] - omega[3];", "out->omr = omega[0] + omega[1] - omega[2] - omega[3];"),
 ("mixer: cmd truncated", "smc_mixer.c", "out->cmd[i] = (int32_t)(((x > cmax) ? cmax : x) + 0.5f);", "out->cmd[i] = (int32_t)((x > cmax) ? cmax : x);"),
 ("mixer: failsafe not clamped", "smc_mixer.c", ": smc_clampf(0.25f * c->failsafe_u1, c->T_min, c->T_max);", ": 0.25f * c->failsafe_u1;"),
 ("mixer: no COLLECTIVE_MOVED flag", "smc_mixer.c", "      flags |= SMC_MIX_COLLECTIVE_MOVED;", ""),
 ("ctrl: arming on unclamped setpoint", "smc_controller.c", "  status |= smc_arm(ctrl, o, slope);", "  { struct smc_output t = *o; memcpy(t.sp, in->sp, sizeof t.sp); status |= smc_arm(ctrl, &t, slope); }"),
 ("ctrl: clamp also at the limit", "smc_controller.c", "    if (sp[i] < lo[i] || sp[i] > hi[i]) {", "    if (sp[i] <= lo[i] || sp[i] >= hi[i]) {"),
 ("ctrl: bound inclusive -> exclusive", "smc_controller.c", "    const uint32_t lane = 0x80000000u + smc_abs_bits(b[i]);", "    const uint32_t lane = 0x7FFFFFFFu + smc_abs_bits(b[i]);"),
 ("ctrl: safe output not zero torque", "smc_controller.c", "  memset(out, 0, sizeof(*out));\n  for (int i = 0; i < SMC_AXES; i++) {\n    out->f[i] = 1.0f;", "  *out = ctrl->last;\n  for (int i = 0; i < SMC_AXES; i++) {\n    out->f[i] = 1.0f;"),
 ("ctrl: hold repeats only u", "smc_controller.c", "    *out = ctrl->last;\n    out->status = status | SMC_STATUS_HOLD;", "    memset(out, 0, sizeof(*out)); memcpy(out->u, ctrl->last.u, sizeof out->u); for (int i = 0; i < 3; i++) out->f[i] = 1.0f;\n    out->status = status | SMC_STATUS_HOLD;"),
 ("math: tiny powers flushed", "smc_fmath.h", "const float p = (a == 0.0f) ? 0.0f : smc_pow_k(k, a);", "const float p = (a < 1e-30f) ? 0.0f : smc_pow_k(k, a);"),
 ("slope: ticks wrap", "smc_slope.h", "  if (s->ticks < UINT32_MAX && (float)s->ticks * dt < SMC_SLOPE_SETTLED * tau_f) {", "  if (s->ticks <= UINT32_MAX && dt > 0.0f && tau_f > 0.0f) {"),
 ("mixer: flight collective not capped", "smc_mixer.c", "    coll = smc_clampf(req, lo, (hi > lo) ? hi : lo);", "    coll = (req < lo) ? lo : req; (void)hi;"),
 ("mixer: yaw room ignores rp", "smc_mixer.c", "        const float lim = (room - (rp[i] - rp[j])) / dy;", "        const float lim = room / dy + 0.0f * rp[i];"),
 ("law: NTSMC 2-r replaced by r", "smc_fmath.h", "  const float p2r = (a * a) / pr;", "  const float p2r = pr;"),
 ("law: tanh boundary layer ignored", "smc_math.h", "    return smc_tanh_k(sigma / phi_bl);", "    return smc_tanh_k(sigma) + 0.0f * phi_bl;"),
 ("dob: realised acceleration enters z with + sign", "smc_dob.h", "float z = prev->z - c->Ldt * (prev->raw + a_prev);", "float z = prev->z - c->Ldt * (prev->raw - a_prev);"),
 ("dob: z not re-anchored at the clamp (windup)", "smc_dob.h", "    z = raw - lxd;\n", ""),
 ("dob: low-pass bypassed", "smc_dob.h", "next->est = est + c->beta * (raw - est);", "next->est = raw;"),
 ("dob: filter coefficient tau/(tau+2dt)", "smc_dob.c", "c->beta = dt / (g->dob_tau + dt);", "c->beta = dt / (g->dob_tau + 2.0f * dt);"),
 ("dob: anchor ignores the rate", "smc_dob.c", "d->z = e - c->L * xdot;", "d->z = e;"),
 ("dob: anchor not clamped", "smc_dob.c", "const float e = smc_clampf(est, -c->dmax, c->dmax);", "const float e = est + 0.0f * c->dmax;"),
 ("dob: fade drops the estimate at once", "smc_dob.c", "d->est -= c->beta * d->est;", "d->est = 0.0f;"),
 ("ctrl: mixer feedback ignored", "smc_controller.c", "const float *u_real = ctrl->fb_valid ? ctrl->fb_u : ctrl->last.u;", "const float *u_real = ctrl->last.u;"),
 ("ctrl: shortfall not in the realised acceleration", "smc_controller.c", "const float a_prev = ctrl->dob_v_prev[i] + (u_real[i] - ctrl->dob_u_inv[i]) * ctrl->dob_inv_j[i];", "const float a_prev = ctrl->dob_v_prev[i] + 0.0f * u_real[i];"),
 ("ctrl: estimate added to v", "smc_controller.c", "    v[i] -= o->dhat[i];", "    v[i] += o->dhat[i];"),
 ("ctrl: J' of the observer without m c^2", "smc_controller.c", "ctrl->dob_inv_j[i] = 1.0f / ctrl->model_c.j[i];", "ctrl->dob_inv_j[i] = 1.0f / ((i == 0) ? ctrl->cfg.model.Jxx : (i == 1) ? ctrl->cfg.model.Jyy : ctrl->model_c.j[i]);"),
 ("ctrl: SAFE keeps the estimate", "smc_controller.c", "    smc_dob_sync(ctrl, SMC_DOB_SYNC_RESET);\n    smc_incr_sync", "    smc_dob_sync(ctrl, SMC_DOB_SYNC_ANCHOR);\n    smc_incr_sync"),
 ("ctrl: hold does not freeze the estimate", "smc_controller.c", "    smc_dob_sync(ctrl, SMC_DOB_SYNC_ANCHOR);\n    smc_incr_sync(ctrl, SMC_INCR_SYNC_LAST);\n  } else {", "    smc_incr_sync(ctrl, SMC_INCR_SYNC_LAST);\n  } else {"),
 ("ctrl: switch into an observer law not anchored", "smc_controller.c", "  if (smc_law_has_dob(law) && !smc_law_has_dob(ctrl->cfg.law)) {", "  if (false) {"),
 ("config: observer L dt <= 2 accepted", "smc_config.c", "if (!(g->axis[i].dob_L * dt < 2.0f)) {", "if (!(g->axis[i].dob_L * dt <= 2.0f)) {"),
 ("config: dob_tau = 0 refused", "smc_params.def", "SMC_PB_CO, CODE(SMC_ERR_DOB_TAU),", "SMC_PB_OO, CODE(SMC_ERR_DOB_TAU),"),
 ("config: SMC_DOB on the NTSMC surface", "smc_config.h", "    case SMC_LAW_SMC_DOB: return SMC_LAW_SMC;", "    case SMC_LAW_SMC_DOB: return SMC_LAW_NTSMC;"),
 # the incremental laws ismc, intsmc (smc_incr.[ch], CONTROL_SPEC 4.7): from index 67
 ("incr: filter input column sign", "smc_incr.c", "c->fb[1] = -c->fa[1][0];", "c->fb[1] = c->fa[1][0];"),
 ("incr: filter DC gain not unity", "smc_incr.c", "c->fb[0] = 1.0f - c->fa[0][0];", "c->fb[0] = 1.0f - 0.99f * c->fa[0][0];"),
 ("incr: damping term sign", "smc_incr.c", "c->fa[1][1] = ed * (cw - a * s);", "c->fa[1][1] = ed * (cw + a * s);"),
 ("incr: series sin/x near zeta = 1 off", "smc_incr.c", "sT = 1.0f + q / 6.0f *", "sT = 1.0f + q / 3.0f *"),
 ("incr: overdamped sinh as cosh", "smc_incr.c", "sT = 0.5f * (ep - em) / x;", "sT = 0.5f * (ep + em) / x;"),
 ("incr: exp kernel log2(e) rounded", "smc_incr.c", "const float y = x * 1.442695041f;", "const float y = x * 1.4427f;"),
 ("incr: actuator lag gain tanh only", "smc_incr.c", "return 2.0f * t / (1.0f + t);", "return t;"),
 ("incr: actuator model skipped", "smc_incr.h", "const float act = prev->act[i] + c->act_k * (u_real[i] - prev->act[i]);", "const float act = u_real[i] + 0.0f * c->act_k * prev->act[i];"),
 ("incr: u_f not through the same filter", "smc_incr.h", "    smc_incr_lpf2(c, &uf, &ufd, act);\n", "    uf = act;\n"),
 ("incr: increment adds omegadot_f", "smc_incr.h", "u[i] = s->u_f[i] + j[i] * (nu[i] - s->accel_f[i]);", "u[i] = s->u_f[i] + j[i] * (nu[i] + s->accel_f[i]);"),
 ("incr: Mdot term of the p-row dropped", "smc_incr.h", "nu[0] = v[0] - v[2] * t->stheta - psid * thd * t->ctheta;", "nu[0] = v[0] - v[2] * t->stheta;"),
 ("incr: q-row Mdot sign", "smc_incr.h", "- thd * phid * t->sphi + psid * phid * ccth", "+ thd * phid * t->sphi + psid * phid * ccth"),
 ("incr: anchor keeps a rate as acceleration", "smc_incr.c", "    s->accel_f[i] = 0.0f;", "    s->accel_f[i] = rates[i];"),
 ("incr: anchor at zero torque always", "smc_incr.c", "    s->u_f[i] = u_real[i];", "    s->u_f[i] = 0.0f * u_real[i];"),
 ("ctrl: incr ignores the mixer's report", "smc_controller.c", "  if (ctrl->fb_valid) {\n    return ctrl->fb_u;\n  }\n", ""),
 ("ctrl: incr after SAFE anchored at the last command", "smc_controller.c", "    smc_incr_sync(ctrl, SMC_INCR_SYNC_ZERO);\n  }", "    smc_incr_sync(ctrl, SMC_INCR_SYNC_LAST);\n  }"),
 ("ctrl: incr hold does not re-anchor", "smc_controller.c", "    smc_incr_sync(ctrl, SMC_INCR_SYNC_LAST);\n  } else {", "  } else {"),
 ("ctrl: switch into incr not anchored", "smc_controller.c", "  if (smc_law_is_incr(law) && !smc_law_is_incr(ctrl->cfg.law)) {", "  if (false) {"),
 ("ctrl: ismc <-> intsmc re-anchors", "smc_controller.c", "  if (smc_law_is_incr(law) && !smc_law_is_incr(ctrl->cfg.law)) {", "  if (smc_law_is_incr(law)) {"),
 ("ctrl: incr anchors every tick", "smc_controller.c", "  ctrl->incr_sync = SMC_INCR_SYNC_RUN;\n", ""),
 ("ctrl: incr laws on the model inversion", "smc_controller.c", "  if (ctrl->is_incr) {\n    /* spec 4.7", "  if (false) {\n    /* spec 4.7"),
 ("config: incr wn dt < 2 pi accepted", "smc_config.c", "if (!(g->incr_wn * dt < SMC_PI)) {", "if (!(g->incr_wn * dt < 2.0f * SMC_PI)) {"),
 ("config: incr act_tau = 0 refused", "smc_params.def", "SMC_PB_CO, CODE(SMC_ERR_INCR_ACT_TAU),", "SMC_PB_OO, CODE(SMC_ERR_INCR_ACT_TAU),"),
 ("config: incr zeta unbounded", "smc_params.def", "0.0, 10.0, SMC_PB_OC, CODE(SMC_ERR_INCR_ZETA),", "0.0, 1000.0, SMC_PB_OC, CODE(SMC_ERR_INCR_ZETA),"),
 ("config: INTSMC on the SMC surface", "smc_config.h", "    case SMC_LAW_INTSMC: return SMC_LAW_NTSMC;", "    case SMC_LAW_INTSMC: return SMC_LAW_SMC;"),
 ("config: incr rules skipped", "smc_config.c", "(enum smc_err)(SMC_ERR_COUNT - 1));", "(enum smc_err)(SMC_ERR_INCR_WN - 1));"),
 # the shared parameters' table (smc_params_setup.def)
 ("config: Jr < 0 accepted", "smc_params_setup.def", "N(1.85e-5), 0.0, INFINITY, SMC_PB_CO,", "N(1.85e-5), -1.0, INFINITY, SMC_PB_CO,"),
 ("config: Jr = 0 refused", "smc_params_setup.def", "N(1.85e-5), 0.0, INFINITY, SMC_PB_CO,", "N(1.85e-5), 0.0, INFINITY, SMC_PB_OO,"),
 ("config: arm threshold 0 accepted", "smc_params_setup.def", "N(1.0), 0.0, INFINITY, SMC_PB_OO,", "N(1.0), 0.0, INFINITY, SMC_PB_CO,"),
 ("config: model rows skipped", "smc_config.c", "SMC_SG_MODEL, SMC_ERR_MODEL_MASS, SMC_ERR_MODEL_COM);", "SMC_SG_MODEL, SMC_ERR_MODEL_MASS, SMC_ERR_MODEL_ARM);"),
 ("mixer: T_min < T_max not checked", "smc_mixer.c", "  if (!(c->T_max > c->T_min)) {", "  if (!(c->T_max >= 0.0f)) {"),
 # the slope's arming inside the SVNTSMC law (smc_surface.h, issue 21)
 ("slope: armed fdot not scaled by 1 - f0", "smc_surface.h", "      fdot = (1.0f - f) * fdot;", "      fdot = fdot + 0.0f * f;"),
 ("slope: armed f0 not kept", "smc_surface.h", "      *f0_out = f;", "      *f0_out = 1.0f;"),
]


# MUTANTS_TESTS=REGEX runs only the matching core tests (ctest -R), MUTANTS_JOBS=N
# runs them N at a time: a quicker check of the mutants of one concept on a
# loaded machine (the default, every core test, is the reference).
CTEST_EXTRA = ((["-R", os.environ["MUTANTS_TESTS"]] if os.environ.get("MUTANTS_TESTS") else []) +
               (["-j", os.environ["MUTANTS_JOBS"]] if os.environ.get("MUTANTS_JOBS") else []))


def main():
    only = set(sys.argv[1:])
    work = tempfile.mkdtemp(prefix="smc_mutants_")
    core, build, proj = (os.path.join(work, d) for d in ("core", "build", "proj"))
    os.makedirs(proj)
    with open(os.path.join(proj, "CMakeLists.txt"), "w") as f:
        f.write(PROJECT)
    shutil.copytree(SRC, core)
    subprocess.run(["cmake", "-S", proj, "-B", build, "-DCMAKE_BUILD_TYPE=RelWithDebInfo",
                    "-DCORE=" + core, "-DTESTS=" + HERE], check=True, capture_output=True)
    survived = 0
    for idx, (name, fname, old, new) in enumerate(M):
        if only and str(idx) not in only:
            continue
        shutil.rmtree(core)
        shutil.copytree(SRC, core)
        for fn in os.listdir(core):
            os.utime(os.path.join(core, fn))  # copies keep old mtimes: force a rebuild
        path = os.path.join(core, fname)
        with open(path) as f:
            text = f.read()
        if old not in text:
            print("%2d %-45s NOT APPLIED" % (idx, name), flush=True)
            continue
        with open(path, "w") as f:
            f.write(text.replace(old, new, 1))
        b = subprocess.run(["cmake", "--build", build, "-j2"], capture_output=True, text=True)
        if b.returncode != 0:
            print("%2d %-45s BUILD FAILED" % (idx, name), flush=True)
            continue
        t = subprocess.run(["ctest", "-LE", "slow", "--timeout", "300"] + CTEST_EXTRA, cwd=build,
                           capture_output=True, text=True)
        failed = [l.split("- ")[1].split()[0] for l in t.stdout.splitlines()
                  if l.startswith("\t") and "(" in l]
        if t.returncode != 0:
            print("%2d %-45s KILLED by %s" % (idx, name, ",".join(failed)), flush=True)
        else:
            survived += 1
            print("%2d %-45s SURVIVED" % (idx, name), flush=True)
    shutil.rmtree(work)
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main())
