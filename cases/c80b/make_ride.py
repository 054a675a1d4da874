#!/usr/bin/env python3
"""Writes cases/c80b/ride.toml: the C80B gondola on two three-piece bogies in the layout of the seed
paper's model (car body, 80 t cargo, 2 bolsters, 4 side frames, 4 wheelsets), from the parameters below.
Every number has its source or the reason for the assumption next to it (docs/job.md, "The model").
The preloads of the suspension elements are the static load distribution, computed here, so that the
car starts in static equilibrium with every element at zero deflection.
Usage: make_ride.py [--wheel lmlike|s1002] [--load loaded|empty] [OUT.toml]  (default: the LM-like stand-in, loaded,
cases/c80b/ride.toml; --load empty: the tare car without its cargo, cases/c80b/ride_empty.toml, docs/job.md "The empty car")
"""
import os
import sys

G = 9.81
# --- masses and inertias --------------------------------------------------------------------------
# The tare car body: the FE body's mass properties (issue 12, cases/c80b/fe, docs/fe.md "The mass of the car
# body": `railflex fe check` of c80b_empty.bdf, lumped mass, 0.1 m mesh, the coupler masses spread over the
# draft sills): 11 380 kg, centre of mass 1.7237 m above the rail top, Jx/Jy/Jz 24 176 / 201 568 / 205 100 kg m^2
# about it (round 4, with the coupler masses on single grids: 1.711 m, 24 385 / 205 980 / 209 245). With the
# bogie parts below (2 x 3 806 kg) the car's tare is 18 992 kg, under the C80 family's 20 t (REFERENCES 1).
# (Until round 4 the tare body was Zhai's 90 t loaded 25 t-axle-load body less the cargo, 10 000 kg at an
# assumed 1.40 m: another car.)
TARE_KG, TARE_J, Z_TARE = 11380.0, (24176.0, 201568.0, 205100.0), 1.7237
# The 80 t cargo (C80 family load, REFERENCES 1) is its own body in the paper's model; its inertia keeps the
# radii of gyration of Zhai's loaded 90 t body (appendix table, 25 t axle-load freight car: Jx/Jy/Jz 1.148e5 /
# 1.381e6 / 1.4075e6 kg m^2), J scaled by mass: an assumption (a coal load's own inertia is not published).
ZHAI_LOADED_KG, ZHAI_LOADED_J = 90000.0, (1.148e5, 1.381e6, 1.4075e6)
CARGO_KG = 80000.0
CARGO_J = tuple(CARGO_KG / ZHAI_LOADED_KG * j for j in ZHAI_LOADED_J)
LOADED_KG = TARE_KG + CARGO_KG           # the loaded car body that the bogies carry
BOLSTER_KG, BOLSTER_J = 596.0, (100.0, 40.0, 244.0)      # Zhai: 596 kg, Jz 244; Jx, Jy not given: assumed
SIDEFRAME_KG, SIDEFRAME_J = 460.0, (20.0, 192.0, 175.0)  # Zhai: 460 kg, Jy 192, Jz 175; Jx assumed
WHEELSET_KG, WHEELSET_J = 1145.0, (700.0, 100.0, 700.0)  # Zhai
# --- geometry (m; x forward, y left, z up from the rail top) ---------------------------------------
BOGIE_X = 4.6            # Zhai: bogie centres 9.2 m apart
HALF_WHEELBASE = 0.915   # Zhai: wheelbase 1830 mm
WHEEL_R = 0.42           # Zhai: wheel radius 0.42 m (C80B: 840 mm wheels)
HALF_JOURNAL = 0.978     # assumed: journal (side frame) half spacing 1956 mm of standard-gauge freight bogies
Z_SIDEFRAME = 0.45       # assumed: side frame centre of mass a little above the axle
Z_NEST = 0.50            # assumed: where the spring nest acts between side frame and bolster
Z_BOLSTER = 0.55         # assumed
Z_CENTRE_PLATE = 0.75    # assumed: upper centre plate height above the rail
HALF_SIDE_BEARING = 0.76 # assumed: side bearings 1520 mm apart
Z_SIDE_BEARING = 0.78
Z_CARGO = 2.10           # assumed: floor 1.1 m above the rail, about 2 m of coal (87 m^3, 80 t)
# --- suspension ---------------------------------------------------------------------------------------
# Zhai (REFERENCES 1); per spring nest and per axle box, checked by the static deflections printed below.
PRIMARY_K = (3.6e6, 3.6e6, 17.0e6)       # adapter pads, per axle box
# Pad damping: a stand-in for the rubber's hysteresis, 5 % of critical for the wheelset on its pads.
PRIMARY_C = tuple(0.05 * 2.0 * (k * WHEELSET_KG / 2.0) ** 0.5 for k in PRIMARY_K)
SECONDARY_K = (6.5e6, 6.5e6, 5.9e6)      # spring nest (incl. the wedge springs), per side frame
# Warp (parallelogram) stiffness: the K6's cross bracing (交叉支撑), two diagonal bars joining each side frame's
# lower chord to the other side frame's, as suspension.cross_bracing (docs/suspension.md). Bar ends assumed
# 0.35 m fore and aft of the side frame centre at 0.1 m below its centre of mass; bar axial stiffness with its
# elastic end joints assumed 20 MN/m (a steel tube of about 5 cm^2 over 2.1 m is 50 MN/m; the rubber joints in
# series halve it and more): warp stiffness 32 k a^2 b^2 / L^2 = 17.4 MN m/rad per bogie, elastic, in parallel
# with the wedges' friction couple (below). The K6's own value is not public.
BRACE_ARM, BRACE_DZ, BRACE_K, BRACE_C = 0.35, -0.10, 20.0e6, 2.0e4
# Friction wedges (issue 11): two variable-friction wedges per side frame (the paper's 8 wedges) as
# suspension.friction_wedge force elements between side frame and bolster (docs/suspension.md: why not as
# bodies). Wedge angle 36.3 deg from the vertical (the generic AAR three-piece truck of REFERENCES 1; the
# K6's own is not public), control spring 0.769 MN/m per wedge (Zhai's wedge spring, REFERENCES 1; taken per
# wedge), mu 0.3 on the column face (assumed: cast wedge on a steel wear plate), no slope-face friction (in
# vertical motion the wedge moves with the bolster and does not slip on its slope face). Bristle stick
# stiffness 2e7 N/m per wedge (assumed: about 0.3 mm of pre-slip at the static friction force), damping
# 2e4 N s/m. The control springs are part of the nest: the nest element keeps the rest of its stiffness.
WEDGE_ANGLE_DEG, WEDGE_MU_COLUMN, WEDGE_K_N_PER_M = 36.3, 0.3, 0.769e6
WEDGE_BRISTLE_K, WEDGE_BRISTLE_C = 2.0e7, 2.0e4
# The wedges sit at the side frame's columns, fore and aft of the bolster end (assumed +-0.2 m): a yaw of the
# bolster in the side frame slides them laterally in opposite directions, so their column friction is a
# friction couple against warp (breakaway 2 e sum F_f per side) besides the cross bracing's elastic moment.
WEDGE_X = 0.20
# Centre plate (suspension.centre_plate): the K6's 375 mm plate (REFERENCES 1) as a unilateral face that
# lifts at its rim in roll; face stiffness 5e8 N/m in full contact (assumed: 0.8 mm under the static load), the
# bowl rim 1e8 N/m along x and y (assumed, steel), yaw friction mu 0.3 (assumed, dry steel bowl) with a
# stick-capable bristle law (5e7 N m/rad stick stiffness, assumed).
CP_R, CP_KZ, CP_CZ, CP_KXY, CP_CXY, CP_MU = 0.1875, 5.0e8, 5.0e4, 1.0e8, 2.0e4, 0.3
# Constant-contact elastic side bearings (suspension.side_bearing; the K6's double-acting type): preload 20 kN
# each, column 4 MN/m, 5 mm of travel to the solid stop, friction of the cap on the body's wear plate mu 0.3
# with the cap's shear stiffness 5 MN/m as the bristle stiffness; damping 5e4 N s/m for the elastomer's
# hysteresis (all assumed: the K6 bearing's own values are not public).
SB_K, SB_C, SB_PRELOAD_N, SB_TRAVEL, SB_MU, SB_SHEAR_K = 4.0e6, 5.0e4, 20.0e3, 0.005, 0.3, 5.0e6
# Pedestals (suspension.pedestal): the adapter's rubber shear pad (Zhai's primary stiffness as the pad, per axle
# box) and the pedestal jaws after a clearance, assumed 2 mm longitudinally and 5 mm laterally each side, jaw
# contact 1e8 N/m (assumed).
PED_GX, PED_GY, PED_STOP_K = 0.002, 0.005, 1.0e8
# Lateral stops (gibs) between each bolster end and its side frame (suspension.lateral_stop): the bolster's inner
# and outer gibs either side of the side frame's column limit the bolster's lateral travel on the nest. The
# K6's clearance is not public: assumed 10 mm each side (of the order of the nest's lateral deflection under the
# car body's largest sway force: 150 kN over two nests of 6.5 MN/m is 11.5 mm); contact stiffness 1e8 N/m as the
# pedestal jaws (assumed, cast steel on a wear liner); rounded over 0.5 mm.
GIB_CLEARANCE_M, GIB_STOP_K, GIB_SMOOTHING_M = 0.010, 1.0e8, 5.0e-4
# Friction law of the centre plates and side bearings: the stick-capable bristle law, as at the wedges (stick
# stiffness 5e7 N m/rad in yaw at the plate, 5 MN/m at the caps: the elements' defaults). Round 3 had to take the
# switching-speed law (the seed paper's) here because the run diverged at 72 m; the cause was the bristle law's
# sliding term, unbounded where the bound falls (fixed in round 7, docs/bogie.md 7.9), and the bristle law now
# runs. The switching law's linear range below 1e-3 rad/s made the plate a yaw damper of about 8.6e6 N m s/rad at
# small rates, which a friction plate is not: with the bristle law the linear critical speed is lower (7.9).
# "switching" remains the option for comparison.
BOWL_FRICTION_LAW = "bristle"
# Wheelset back-to-back distance: 1353 mm, the Chinese standard for freight wheelsets (the C80B's LM wheels on
# CHN60 are set for it; UIC's 1360 mm is S1002's design value). docs/bogie.md: with S1002 on UIC60 1:40 it
# lowers the equivalent conicity and widens the flangeway clearance.
FLANGE_BACK_M = 1.353
# The cargo on the floor: stiff spring-dampers whose forces are the cargo's inertia loads. Stiffness for
# 30 Hz, far above the car body modes and the paper's 25 Hz band, so that the force follows m (a + g).
CARGO_HZ, CARGO_ZETA = 30.0, 0.2
# Every body starts this much lower than its nominal height: the wheels' static approach under the 121.4 kN
# wheel load on S1002/UIC60 at the 1353 mm back-to-back (measured: the wheelsets settle 0.3498 mm below r0 on
# ideal track relative to their rails, railflex run --set element.track.irregularity=none, 30 m; 0.3484 mm under
# the 119.7 kN of the 10 t tare body before round 4). With it and the preloads the car starts at rest in static
# equilibrium, without a drop onto the rails.
CONTACT_APPROACH_M = 0.3498e-3
# The wheel profile: the LM-like stand-in (the default since round 4: plugins/contact/profiles/
# LMlike_standin_wheel.txt, a 1:20 tread with LM's quoted flange height and thickness, every other dimension
# assumed; with it the car is within GB 5599-85 at 50, 100 and 120 km/h and its lateral acceleration is the
# paper's, where S1002 at 1353 mm has almost no tread conicity and runs flange to flange: docs/bogie.md 7.2, 7.4),
# or --wheel s1002 (the MBench S1002, for comparison). Its static approach under the same load is 0.4485 mm
# (measured as above). TB/T 449's real LM coordinates are not public. Profile file and approach per choice:
WHEELS = {"s1002": ("MBench_S1002_v3.prw", CONTACT_APPROACH_M), "lmlike": ("LMlike_standin_wheel.txt", 0.4485e-3)}
# Track that gives (issue 11): under each wheelset a co-moving rails body on the ballasted-track support of
# docs/contact.md section 2.13 (Zhai's 60 kg/m ballasted track reduced by the Winkler beam): vertical
# 168.8 MN/m, 82 kN s/m, 882 kg for both rails; lateral 84.4 MN/m (assumed half the vertical), 82 kN s/m;
# roll 94.06 MN m/rad, 45.7 kN m s/rad, 491.5 kg m^2 (the rails' supports at +-0.7465 m).
RAILS_KG, RAILS_JX = 882.0, 491.5
RAILS_K, RAILS_C = (0.0, 84.4e6, 168.8e6), (0.0, 82.0e3, 82.0e3)
RAILS_KROLL, RAILS_CROLL = 94.06e6, 45.7e3
SPEED_KMH = 100.0        # C80 family maximum service speed (REFERENCES 1); the paper runs the route sample
                         # at the car's maximum running speed (sec. 5.1)
# railflex job's flexible car body: every elastic mode of the reduced FE body up to this frequency, so that its
# first vertical bending (mode 28, 27.26 Hz on fe/make_c80b_fe.py's body) is in; the paper's "first 8 modes"
# are torsion and side-wall modes on this body (6.5-24 Hz). Cost and evidence: docs/job.md, docs/flexbody.md.
JOB_MODES_UP_TO_HZ = 30.0
# The load state (issue 13, "empty and loaded"; docs/job.md, "The empty car"): loaded (the 80 t cargo body on the
# tare body) or empty (the tare body alone, ride_empty.toml). The same car: every element keeps its stiffness and
# its installed geometry, and make_ride.py computes each preload and the static start for the body it carries.
LOAD_STATES = {"loaded": "cases/c80b/ride.toml", "empty": "cases/c80b/ride_empty.toml"}
# The wheels' static approach under the empty car's 23.29 kN wheel load, measured as CONTACT_APPROACH_M (ideal track,
# 30 m, the wheelsets' height above their rails after settling, 2026-12-22): LM-like 0.36746 mm, S1002 0.27285 mm.
# Not Hertz's N^(2/3) from the loaded value (0.149 mm for the LM-like: the car then starts with its wheels in the air):
# part of the approach is the profiles' geometry at the centred position, which does not scale with the load.
EMPTY_APPROACH_M = {"lmlike": 0.36746e-3, "s1002": 0.27285e-3}


def pi():
    return 3.141592653589793


def static_loads(body_kg=LOADED_KG, sb=SB_PRELOAD_N):
    """Static force on each element's upper part (N): the suspension is then in equilibrium at t = 0.
    body_kg: what the bogies carry (the loaded body, or the tare body); sb: the side bearings' static force."""
    cp = (body_kg * G / 2.0) - 2.0 * sb
    nest = (body_kg / 2.0 + BOLSTER_KG) * G / 2.0
    pad = (nest + SIDEFRAME_KG * G) / 2.0
    wheel = (2.0 * pad + WHEELSET_KG * G) / 2.0
    return dict(cargo=CARGO_KG * G, cp=cp, sb=sb, nest=nest, pad=pad, wheel=wheel)


def empty_side_bearing_N():
    """The side bearings' static force under the tare body. A bearing's compression is set by its installed height:
    20 kN (SB_PRELOAD_N) with the loaded body on the centre plates. Unloaded, each centre plate's face springs back by
    (cp_loaded - cp_empty) / CP_KZ, the car body rises that much on the bolster (both rigid, no roll) and every bearing
    extends by it: sb = SB_PRELOAD_N - SB_K (cp_loaded - cp_empty) / CP_KZ with cp_empty = m_tare g / 2 - 2 sb, i.e.
    sb = (SB_PRELOAD_N - r (cp_loaded - m_tare g / 2)) / (1 + 2 r), r = SB_K / CP_KZ. The solid stop is installed too:
    SB_TRAVEL below the loaded position, so (SB_PRELOAD_N - sb) / SB_K farther from the empty one (travel_m below)."""
    r = SB_K / CP_KZ
    return (SB_PRELOAD_N - r * (static_loads()["cp"] - TARE_KG * G / 2.0)) / (1.0 + 2.0 * r)


def fmt(v):
    return "[" + ", ".join("%.10g" % x for x in v) + "]"


def main():
    global CONTACT_APPROACH_M
    args = sys.argv[1:]
    wheel = "lmlike"
    if args[:1] == ["--wheel"]:
        if len(args) < 2 or args[1] not in WHEELS:
            sys.exit("make_ride.py: --wheel expects one of %s, found %s" % (", ".join(sorted(WHEELS)), args[1:2] or "nothing"))
        wheel, args = args[1], args[2:]
    load = "loaded"
    if args[:1] == ["--load"]:
        if len(args) < 2 or args[1] not in LOAD_STATES:
            sys.exit("make_ride.py: --load expects one of %s, found %s" % (", ".join(sorted(LOAD_STATES)), args[1:2] or "nothing"))
        load, args = args[1], args[2:]
    loaded = load == "loaded"
    out = args[0] if args else LOAD_STATES[load]
    wheel_file, CONTACT_APPROACH_M = WHEELS[wheel]
    body_kg = LOADED_KG if loaded else TARE_KG   # what the bogies carry
    L = static_loads() if loaded else static_loads(TARE_KG, empty_side_bearing_N())
    if not loaded:
        CONTACT_APPROACH_M = EMPTY_APPROACH_M[wheel]
    total_kg = body_kg + 2 * BOLSTER_KG + 4 * SIDEFRAME_KG + 4 * WHEELSET_KG
    tare_total_kg = total_kg - (body_kg - TARE_KG)
    if tare_total_kg >= 20000.0:   # the C80 family's tare is under 20 t (REFERENCES 1)
        sys.exit("make_ride.py: the car's tare %.0f kg (body and bogie parts) is not under the C80's 20 t" % tare_total_kg)
    omega_bounce = (2.0 * 2.0 * SECONDARY_K[2] / body_kg) ** 0.5
    nest_deflection = L["nest"] / SECONDARY_K[2]
    wedge_fs0 = WEDGE_K_N_PER_M * nest_deflection          # each control spring's static force
    nest_k = (SECONDARY_K[0], SECONDARY_K[1], SECONDARY_K[2] - 2 * WEDGE_K_N_PER_M)
    th = WEDGE_ANGLE_DEG * pi() / 180.0
    import math
    wedge_ff_load = WEDGE_MU_COLUMN * wedge_fs0 * math.cos(th) / (math.sin(th) - WEDGE_MU_COLUMN * math.cos(th))
    wedge_ff_unload = WEDGE_MU_COLUMN * wedge_fs0 * math.cos(th) / (math.sin(th) + WEDGE_MU_COLUMN * math.cos(th))
    cp_drop = L["cp"] / CP_KZ                 # the centre plate's static approach: the car body sits that much lower
    cp_yaw_friction = CP_MU * L["cp"] * 2.0 * CP_R / 3.0          # mu N 2R/3 (docs/suspension.md)
    sb_yaw_friction = 2 * SB_MU * L["sb"] * HALF_SIDE_BEARING  # two bearings, opposite slip
    brace_l2 = (2 * BRACE_ARM) ** 2 + (2 * HALF_JOURNAL) ** 2
    brace_warp = 32 * BRACE_K * BRACE_ARM ** 2 * HALF_JOURNAL ** 2 / brace_l2
    warp_friction = 2 * 2 * WEDGE_X * wedge_ff_load            # two sides, front and rear wedge, loading bound
    w_cargo = 2 * pi() * CARGO_HZ
    cargo_k = CARGO_KG * w_cargo ** 2
    cargo_j, tare_j = CARGO_J, TARE_J
    cargo_kr = tuple(j * w_cargo ** 2 for j in cargo_j)
    rails_drop = (2 * L["wheel"] + RAILS_KG * G) / RAILS_K[2]   # the rails' static deflection (axle load, own weight)
    track_drop = rails_drop                                      # the vehicle rides down with the rails
    s = []
    w = s.append
    w("# GENERATED by cases/c80b/make_ride.py -- edit the parameters there and rerun it.")
    w("# C80B gondola, %s, on two three-piece bogies over the seed paper's route sample with AAR class 5" % load)
    w("# irregularities. Rigid bodies in the layout of the paper's model (car body, %s2 bolsters," % ("80 t cargo, " if loaded else ""))
    w("# 4 side frames, 4 wheelsets; the paper's 8 wedges are friction_wedge force elements, its 8 bearing")
    w("# saddles are the pedestals' adapters). Non-linear elements (docs/suspension.md): variable-friction wedges")
    w("# at the columns, centre plates that lift at the rim with yaw friction, constant-contact side bearings with")
    w("# preload, friction and a solid stop, pedestals with rubber shear pads and jaw clearances, bolster gibs,")
    w("# cross bracing; every friction contact (wedges, centre plates, side bearings) with the stick-capable %s" % (
        "bristle law" if BOWL_FRICTION_LAW == "bristle" else "bristle law at the wedges, the switching law at plates and bearings"))
    w("# (docs/bogie.md 7.9). Wheel on UIC60 1:40: %s" % (
        "the LM-like stand-in (1:20 tread, LM's quoted flange;" if wheel == "lmlike" else "S1002 (for comparison;"))
    w("# docs/bogie.md 7.2; the real LM/CN60 geometry is not public, docs/contact.md).")
    if not loaded:
        w("# EMPTY CAR (make_ride.py --load empty; docs/job.md, \"The empty car\"): the tare body alone, no cargo body and no")
        w("# cargo link; the same elements as ride.toml with every preload and the static start computed for the tare body.")
    w("#")
    w("# Static checks (computed by make_ride.py from the parameters):")
    w("#   total mass %.0f kg, weight %.1f kN (C80B %s: wedges, adapters, brake gear not modelled);"
      " tare %.0f kg (C80: under 20 t)" % (total_kg, total_kg * G / 1e3, "gross 100 t" if loaded else "tare, under 20 t", tare_total_kg))
    w("#   centre plate %.1f kN each, side bearing %.1f kN, spring nest %.1f kN, axle box %.1f kN, wheel %.1f kN" % (
        L["cp"] / 1e3, L["sb"] / 1e3, L["nest"] / 1e3, L["pad"] / 1e3, L["wheel"] / 1e3))
    w("#   all vehicle bodies start %.3f mm below nominal: the static wheel-rail approach and the rails' static"
      " deflection %.3f mm (axle load and their own weight)" % (1e3 * (CONTACT_APPROACH_M + track_drop), 1e3 * rails_drop))
    w("#   static deflection: spring nest %.1f mm, adapter pad %.2f mm, centre plate %.2f mm, side bearing %.1f mm (preload)" % (
        1e3 * L["nest"] / SECONDARY_K[2], 1e3 * L["pad"] / PRIMARY_K[2], 1e3 * cp_drop, 1e3 * L["sb"] / SB_K))
    w("#   car body bounce on the nests %.2f Hz; per wedge: control spring %.1f kN static, friction bound %.1f kN"
      " loading, %.1f kN unloading (%.1f %% / %.1f %% of the nest load for the pair)" % (
        omega_bounce / (2 * pi()), wedge_fs0 / 1e3, wedge_ff_load / 1e3, wedge_ff_unload / 1e3,
        200 * wedge_ff_load / L["nest"], 200 * wedge_ff_unload / L["nest"]))
    w("#   yaw friction of the car body on a bogie: centre plate %.1f kN m + side bearings %.1f kN m; bogie warp:"
      " cross bracing %.2f MN m/rad, wedge friction couple %.1f kN m (loading)%s" % (
        cp_yaw_friction / 1e3, sb_yaw_friction / 1e3, brace_warp / 1e6, warp_friction / 1e3,
        "; cargo link %.3g N/m (%.0f Hz)" % (cargo_k, CARGO_HZ) if loaded else ""))
    w("")
    w("[case]")
    w('id = "c80b_ride%s"' % ("" if loaded else "_empty"))
    w('description = "C80B gondola, %s, route sample with AAR class 5 irregularities, %.0f km/h"' % (load, SPEED_KMH))
    w("seed = 1")
    w("gravity_m_per_s2 = %.2f" % G)
    w("")
    w("[job]")
    w("# railflex job's car body (docs/job.md): the seed paper's rigid-flexible model by default, the FE body of")
    w("# fe/make_c80b_fe.py with every elastic mode up to 30 Hz: on this FE body the first vertical bending is")
    w("# mode 28 at 27.3 Hz, above the paper's 8 modes (docs/flexbody.md); --body-model rigid runs the rigid body below")
    w('body_model = "flexible"')
    w("modes_up_to_hz = %g" % JOB_MODES_UP_TO_HZ)
    if not loaded:
        w("# the empty car: no cargo loads in the fatigue load map (the FE body's c80b_loadmap_empty.toml)")
        w('load_state = "empty"')
    w("")
    w("[frame]")
    w("speed_kmh = %.1f" % SPEED_KMH)
    w("s0_m = 0.0")
    w("")
    w("[integrator]")
    w('method = "cvode"')
    w("# rtol 1e-4: forces to about 1e-4 relative, ample for fatigue; at 1e-6 the flange contacts of the R500")
    w("# curve take the integrator to tiny steps and the whole route sample more than 8 times longer")
    w("rtol = 1e-4")
    w("atol = 1e-6")
    w("max_step_s = 0.005")
    w("# the laptop demo: the first 300 m of the route sample (straight, irregularities fading in over 50 m);")
    w("# the whole sample, one fatigue cycle: --set integrator.distance_m=7692")
    w("distance_m = 300.0")
    w('jacobian = "fd"')
    w("")
    w("[output]")
    w("rate_hz = 200")
    if loaded:
        w('channels = ["carbody.acc.*", "cargo.acc.*", "carbody.pos.*", "carbody.angle.*", "cargo_link.force.*",')
    else:   # the same channels less the cargo's
        w('channels = ["carbody.acc.*", "carbody.pos.*", "carbody.angle.*",')
    w('            "cp1.force.*", "cp2.force.*", "sb*.force.z", "nest*.force.z", "ws*_contact.*.vertical_force",')
    w('            "ws*_contact.*.lateral_force", "ws*_contact.*.y_over_q", "wheelset*.pos.y", "gib*.force.y", "track.*"]')
    w("")

    def body(name, mass, j, pos, free, why, drop=0.0):
        w("# " + why)
        w("[[body]]")
        w('name = "%s"' % name)
        w("mass_kg = %.6g" % mass)
        w("inertia_kg_m2 = %s" % fmt(j))
        w("free = [%s]" % ", ".join('"%s"' % f for f in free))
        w("position_m = %s" % fmt((pos[0], pos[1], pos[2] - CONTACT_APPROACH_M - track_drop - drop)))
        w("")

    def marker(name, body_name, pos):
        w("[[marker]]")
        w('name = "%s"' % name)
        w('body = "%s"' % body_name)
        w("position_m = %s" % fmt(pos))
        w("")

    def spring(name, mi, mj, k, c, preload_z, why, kr=None, cr=None):
        w("# " + why)
        w("[[element]]")
        w('name = "%s"' % name)
        w('type = "suspension.spring_damper"')
        w('marker_i = "%s"' % mi)
        w('marker_j = "%s"' % mj)
        w("k_N_per_m = %s" % fmt(k))
        w("c_N_s_per_m = %s" % fmt(c))
        if kr:
            w("k_rot_Nm_per_rad = %s" % fmt(kr))
        if cr:
            w("c_rot_Nm_s_per_rad = %s" % fmt(cr))
        w("preload_N = %s" % fmt((0, 0, preload_z)))
        w("")

    body("carbody", TARE_KG, tare_j, (0, 0, Z_TARE), ["x", "y", "z", "roll", "pitch", "yaw"],
         "tare car body: the FE body's mass, centre and inertia (docs/fe.md); all six coordinates (centre plates, side bearings);"
         " %.3f mm lower: the centre plates' static approach" % (1e3 * cp_drop), drop=cp_drop)
    if loaded:   # the empty car has no cargo body
        body("cargo", CARGO_KG, cargo_j, (0, 0, Z_CARGO), ["x", "y", "z", "roll", "pitch", "yaw"],
           "80 t cargo as a rigid body on the floor (the paper's 'cargo as rigid'); held by cargo_link", drop=cp_drop)
        marker("carbody_cargo_seat", "carbody", (0, 0, Z_CARGO - Z_TARE))
        marker("cargo_centre", "cargo", (0, 0, 0))
        spring("cargo_link", "carbody_cargo_seat", "cargo_centre", (cargo_k,) * 3,
             (2 * CARGO_ZETA * (cargo_k * CARGO_KG) ** 0.5,) * 3, L["cargo"],
             "cargo on the floor: force on the cargo = its inertia load (the paper's cargo inertia channels)",
             kr=cargo_kr, cr=tuple(2 * CARGO_ZETA * (kr * j) ** 0.5 for kr, j in zip(cargo_kr, cargo_j)))
    for b, xb in ((1, BOGIE_X), (2, -BOGIE_X)):
        body("bolster%d" % b, BOLSTER_KG, BOLSTER_J, (xb, 0, Z_BOLSTER), ["x", "y", "z", "roll", "yaw"],
             "bolster of bogie %d; pitch held (the paper's bolster has no pitch)" % b)
        # centre plate: bolster bowl under the car body's centre sill
        marker("bolster%d_cp" % b, "bolster%d" % b, (0, 0, Z_CENTRE_PLATE - Z_BOLSTER))
        marker("carbody_cp%d" % b, "carbody", (xb, 0, Z_CENTRE_PLATE - Z_TARE))
        w("# centre plate %d: force.x/y/z = force on the car body (the paper's centre-plate loads)" % b)
        w("[[element]]")
        w('name = "cp%d"' % b)
        w('type = "suspension.centre_plate"')
        w('marker_i = "bolster%d_cp"' % b)
        w('marker_j = "carbody_cp%d"' % b)
        w("radius_m = %.10g" % CP_R)
        w("k_z_N_per_m = %.10g" % CP_KZ)
        w("c_z_N_s_per_m = %.10g" % CP_CZ)
        w("k_xy_N_per_m = %s" % fmt((CP_KXY, CP_KXY, 0)))
        w("c_xy_N_s_per_m = %s" % fmt((CP_CXY, CP_CXY, 0)))
        w("mu = %.10g" % CP_MU)
        w('friction_law = "%s"' % BOWL_FRICTION_LAW)
        w("")
        for side, ys in (("L", 1), ("R", -1)):
            marker("bolster%d_sb%s" % (b, side), "bolster%d" % b, (0, ys * HALF_SIDE_BEARING, Z_SIDE_BEARING - Z_BOLSTER))
            marker("carbody_sb%d%s" % (b, side), "carbody", (xb, ys * HALF_SIDE_BEARING, Z_SIDE_BEARING - Z_TARE))
            w("# side bearing %d%s: constant contact; force.z = force on the car body (the paper's side-bearing loads)" % (b, side))
            w("[[element]]")
            w('name = "sb%d%s"' % (b, side))
            w('type = "suspension.side_bearing"')
            w('marker_i = "bolster%d_sb%s"' % (b, side))
            w('marker_j = "carbody_sb%d%s"' % (b, side))
            w("k_z_N_per_m = %.10g" % SB_K)
            w("c_z_N_s_per_m = %.10g" % SB_C)
            w("preload_N = %.10g" % L["sb"])
            w("travel_m = %.10g" % (SB_TRAVEL + (SB_PRELOAD_N - L["sb"]) / SB_K))   # the solid stop's installed height
            w("mu = %.10g" % SB_MU)
            w('friction_law = "%s"' % BOWL_FRICTION_LAW)
            w("bristle_stiffness_N_per_m = %.10g" % SB_SHEAR_K)
            w("free_length_m = %s" % fmt((0, 0, -cp_drop)))
            w("")
            sf = "sideframe%d%s" % (b, side)
            body(sf, SIDEFRAME_KG, SIDEFRAME_J, (xb, ys * HALF_JOURNAL, Z_SIDEFRAME), ["x", "y", "z", "pitch", "yaw"],
                 "side frame; roll held: no element restrains it (nest and pads act on its axis)")
            marker("%s_nest" % sf, sf, (0, 0, Z_NEST - Z_SIDEFRAME))
            marker("bolster%d_nest%s" % (b, side), "bolster%d" % b, (0, ys * HALF_JOURNAL, Z_NEST - Z_BOLSTER))
            spring("nest%d%s" % (b, side), "%s_nest" % sf, "bolster%d_nest%s" % (b, side), nest_k, (0, 0, 0),
                   L["nest"] - 2 * wedge_fs0, "spring nest: load coils (the wedges' control springs are in the wedge"
                   " elements)")
            for wedge, xs in (("front", 1), ("rear", -1)):
                marker("%s_col_%s" % (sf, wedge), sf, (xs * WEDGE_X, 0, Z_NEST - Z_SIDEFRAME))
                marker("bolster%d_%s%s" % (b, wedge, side), "bolster%d" % b,
                       (xs * WEDGE_X, ys * HALF_JOURNAL, Z_NEST - Z_BOLSTER))
                w("# friction wedge (%s) of nest %d%s: variable friction, bristle law (docs/suspension.md)" % (wedge, b, side))
                w("[[element]]")
                w('name = "wedge%d%s_%s"' % (b, side, wedge))
                w('type = "suspension.friction_wedge"')
                w('marker_i = "%s_col_%s"' % (sf, wedge))
                w('marker_j = "bolster%d_%s%s"' % (b, wedge, side))
                w("wedge_angle_deg = %.10g" % WEDGE_ANGLE_DEG)
                w("mu_column = %.10g" % WEDGE_MU_COLUMN)
                w("mu_slope = 0.0")
                w("control_spring_k_N_per_m = %.10g" % WEDGE_K_N_PER_M)
                w("control_spring_preload_N = %.10g" % wedge_fs0)
                w("bristle_stiffness_N_per_m = %.10g" % WEDGE_BRISTLE_K)
                w("bristle_damping_N_s_per_m = %.10g" % WEDGE_BRISTLE_C)
                w("")
            marker("%s_gib" % sf, sf, (0, 0, Z_BOLSTER - Z_SIDEFRAME))
            marker("bolster%d_gib%s" % (b, side), "bolster%d" % b, (0, ys * HALF_JOURNAL, 0))
            w("# lateral stops (gibs) of bolster %d at side frame %s; force.y = force on the bolster" % (b, side))
            w("[[element]]")
            w('name = "gib%d%s"' % (b, side))
            w('type = "suspension.lateral_stop"')
            w('marker_i = "%s_gib"' % sf)
            w('marker_j = "bolster%d_gib%s"' % (b, side))
            w("clearance_m = %.10g" % GIB_CLEARANCE_M)
            w("stop_k_N_per_m = %.10g" % GIB_STOP_K)
            w("smoothing_m = %.10g" % GIB_SMOOTHING_M)
            w("")
            marker("%s_brace" % sf, sf, (0, 0, BRACE_DZ))
        w("# cross bracing of bogie %d: two diagonal bars between the side frames' lower chords" % b)
        w("[[element]]")
        w('name = "brace%d"' % b)
        w('type = "suspension.cross_bracing"')
        w('marker_i = "sideframe%dL_brace"' % b)
        w('marker_j = "sideframe%dR_brace"' % b)
        w("arm_m = %.10g" % BRACE_ARM)
        w("offset_m = %s" % fmt((0, -2 * HALF_JOURNAL, 0)))
        w("bar_k_N_per_m = %.10g" % BRACE_K)
        w("bar_c_N_s_per_m = %.10g" % BRACE_C)
        w("")
    for w_i, xw in enumerate((BOGIE_X + HALF_WHEELBASE, BOGIE_X - HALF_WHEELBASE,
                              -BOGIE_X + HALF_WHEELBASE, -BOGIE_X - HALF_WHEELBASE), start=1):
        b = 1 if w_i <= 2 else 2
        xb = BOGIE_X if b == 1 else -BOGIE_X
        ws = "wheelset%d" % w_i
        body(ws, WHEELSET_KG, WHEELSET_J, (xw, 0, WHEEL_R), ["y", "z", "roll", "yaw"],
             "wheelset %d: the paper's four coordinates; x held (the frame carries it at the speed)" % w_i)
        marker("%s_centre" % ws, ws, (0, 0, 0))
        for side, ys in (("L", 1), ("R", -1)):
            sf = "sideframe%d%s" % (b, side)
            marker("%s_box%s" % (ws, side), ws, (0, ys * HALF_JOURNAL, 0))
            marker("%s_pad%d" % (sf, w_i), sf, (xw - xb, 0, WHEEL_R - Z_SIDEFRAME))
            w("# pedestal %d%s: adapter rubber shear pad, jaw clearances (primary); force on the side frame" % (w_i, side))
            w("[[element]]")
            w('name = "pad%d%s"' % (w_i, side))
            w('type = "suspension.pedestal"')
            w('marker_i = "%s_box%s"' % (ws, side))
            w('marker_j = "%s_pad%d"' % (sf, w_i))
            w("pad_k_N_per_m = %s" % fmt(PRIMARY_K))
            w("clearance_x_m = %.10g" % PED_GX)
            w("clearance_y_m = %.10g" % PED_GY)
            w("stop_k_N_per_m = %.10g" % PED_STOP_K)
            w("c_N_s_per_m = %s" % fmt(PRIMARY_C))
            w("preload_N = %s" % fmt((0, 0, L["pad"])))
            w("")
        w("# rails under wheelset %d: co-moving track mass on its ballasted support (docs/contact.md 2.13)" % w_i)
        w("[[body]]")
        w('name = "rails%d"' % w_i)
        w("mass_kg = %.6g" % RAILS_KG)
        w("inertia_kg_m2 = %s" % fmt((RAILS_JX, 100.0, 100.0)))
        w('free = ["y", "z", "roll"]')
        w("position_m = %s" % fmt((xw, 0, -rails_drop)))
        w("")
        marker("rails%d_centre" % w_i, "rails%d" % w_i, (0, 0, 0))
        marker("ground_rails%d" % w_i, "ground", (xw, 0, 0))
        w("# ballasted-track support of rails %d (force on the rails)" % w_i)
        w("[[element]]")
        w('name = "support%d"' % w_i)
        w('type = "suspension.spring_damper"')
        w('marker_i = "ground_rails%d"' % w_i)
        w('marker_j = "rails%d_centre"' % w_i)
        w("k_N_per_m = %s" % fmt(RAILS_K))
        w("c_N_s_per_m = %s" % fmt(RAILS_C))
        w("k_rot_Nm_per_rad = %s" % fmt((RAILS_KROLL, 0, 0)))
        w("c_rot_Nm_s_per_rad = %s" % fmt((RAILS_CROLL, 0, 0)))
        w("")
        w("# wheel-rail contact, %s on UIC60 1:40 (docs/contact.md: the C80B's LM/CN60 profiles are not public)" % (
            "S1002" if wheel == "s1002" else "the LM-like stand-in (docs/bogie.md 7.2)"))
        w("[[element]]")
        w('name = "ws%d_contact"' % w_i)
        w('type = "contact.wheelset_on_rails"')
        w('rails = "rails%d_centre"' % w_i)
        w('wheelset = "%s_centre"' % ws)
        w('wheel_profile = "../../plugins/contact/profiles/%s"' % wheel_file)
        w('rail_profile = "../../plugins/contact/profiles/MBench_UIC60_v3.prr"')
        w("flange_back_y_m = -0.070")
        w("flange_back_m = %.10g" % FLANGE_BACK_M)
        w("wheel_radius_m = %.3f" % WHEEL_R)
        w('creep_law = "shen_hedrick_elkins"')
        w("normal_damping_N_s_per_m = 1.0e5")
        w("# free spin (the element integrates it with the wheelset's Jy): no steady creep force on ideal track")
        w("spin_inertia_kg_m2 = %.10g" % WHEELSET_J[1])
        w("# tables wider than the default (-20..15 mm): with the class 5 gauge irregularity (widening of")
        w("# about 10 mm at its peaks) the wheel opposite a flange contact shifts outward by more than 15 mm")
        w("table_min_m = -0.025")
        w("table_max_m = 0.035")
        w("")
    w("# the route sample (7692 m, one fatigue cycle) with the FULL AAR class 5 excitation (vertical profile,")
    w("# alignment, cross level, gauge; 1-50 m, seed 1), faded in over the first 50 m (issue 11). The record with")
    w("# the vertical profile only, the excitation of the linear stand-in car, stays beside the case for the")
    w("# benchmark's baseline: --set element.track.irregularity=\"csv\" --set element.track.irregularity_csv=...")
    w("[[element]]")
    w('name = "track"')
    w('type = "track.route"')
    w('route_file = "route_sample.toml"')
    w('irregularity = "aar"')
    w("aar_class = 5")
    w("seed = 1")
    w("band_min_m = 1.0")
    w("band_max_m = 50.0")
    w("fade_in_m = 50.0")
    with open(out + ".tmp", "w") as f:   # atomic: temporary name, fsync, rename
        f.write("\n".join(s) + "\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(out + ".tmp", out)


if __name__ == "__main__":
    main()
