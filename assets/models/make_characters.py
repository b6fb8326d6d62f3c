#!/usr/bin/env python3
"""Writes the two characters of "The Virtual Stuntman" (Faloutsos et al. 2001) as model YAML.

  robot.yaml     the 16-DOF planar "Terminator": planar root (x, y, pitch) + 13 hinges
  skeleton.yaml  the 37-DOF skeleton: free root (6) + 31 rotational DOFs on 16 bodies

Both weigh 89.57 kg and stand 1.80 m. Segment masses, centres of mass and inertias follow
/work/shared/reference/biomechanics-and-control.md section 1b (Winter 2009, Table 4.1, after
Dempster; de Leva 1996 for the hand, the foot and long-axis radii of gyration; solid boxes for
the trunk), joint limits section 2, gains section 4b (the skeleton's ankle scaled to its foot:
FOOT_SCALED_DOFS). Run with python3 (stdlib only):

  python3 assets/models/make_characters.py        # rewrites robot.yaml and skeleton.yaml

Frames: the world is y-up, the character faces +x, its right side is +z, left -z. Every body frame
sits at the joint that moves it and is aligned with the world in the neutral pose (standing, arms
hanging, all joint angles 0). The pelvis frame is at the midpoint of the two hip joint centres.
make_meshes.py imports this module for the segment sizes.
"""
import math
import os
import textwrap

M = 89.57  # kg, body mass of the paper's characters
H = 1.80   # m, stature

# Landmark heights as fractions of H. Limb landmarks: Winter (2009) Fig. 4.1 (Drillis & Contini).
# Trunk levels (L4/L5, T12/L1, C7/T1) are [assumed] in reference section 1b.
LEVEL = {"hip": 0.530, "L4L5": 0.600, "T12L1": 0.680, "C7T1": 0.835, "ear": 0.936,
         "shoulder": 0.818, "knee": 0.285, "ankle": 0.039}

# Segment lengths, m.
L = {
    "pelvis": (LEVEL["L4L5"] - LEVEL["hip"]) * H,      # 0.126, hip line to L4/L5
    "abdomen": (LEVEL["T12L1"] - LEVEL["L4L5"]) * H,   # 0.144
    "thorax": (LEVEL["C7T1"] - LEVEL["T12L1"]) * H,    # 0.279
    "head": (LEVEL["ear"] - LEVEL["C7T1"]) * H,        # 0.182, C7/T1 to ear canal (Dempster head+neck)
    "vertex": (1.0 - LEVEL["C7T1"]) * H,               # 0.297, C7/T1 to the top of the head
    "upper_arm": 0.186 * H,                            # Winter Fig. 4.1
    "forearm": 0.146 * H,
    "hand": 0.108 * H,                                 # wrist to fingertip
    "thigh": 0.245 * H,
    "shank": 0.246 * H,
    "ankle": LEVEL["ankle"] * H,                       # 0.0702, ankle above the sole
    "foot": 0.152 * H,                                 # heel to toe
    "foot_width": 0.055 * H,
}
HEEL_BEHIND_ANKLE = 0.2 * L["foot"]  # [assumed] ankle at 20% of the foot length from the heel
HIP_HALF_WIDTH = 0.09                # [assumed] hip joint centres +-0.09 m (hip width 0.191H is skin to skin)
SHOULDER_HALF_WIDTH = 0.21           # [assumed] shoulder joint centres, inside the 0.259H biacromial width

# Winter Table 4.1 mass fractions; the 10 segments (both sides) sum to exactly 1.000 M.
MASS_FRACTION = {"head": 0.081, "thorax": 0.216, "abdomen": 0.139, "pelvis": 0.142, "upper_arm": 0.028,
                 "forearm": 0.016, "hand": 0.006, "thigh": 0.100, "shank": 0.0465, "foot": 0.0145}
# Trunk boxes (width x depth) for the inertia, [assumed] in reference section 1b.
TRUNK_BOX = {"pelvis": (0.191 * H, 0.11 * H), "abdomen": (0.17 * H, 0.11 * H), "thorax": (0.18 * H, 0.13 * H)}


def mass(segment):
    # 6 decimals are exact for M * fraction here (89.57 * 0.0465 = 4.165005).
    return round(MASS_FRACTION[segment] * M, 6)


def limb_inertia(m, length, rg_transverse, rg_long):
    """(Ixx, Iyy, Izz) about the COM of a limb along y: transverse about x and z, long about y."""
    t = m * (rg_transverse * length) ** 2
    return (t, m * (rg_long * length) ** 2, t)


def box_inertia(m, width, height, depth):
    """Solid box: width along z, height along y, depth along x."""
    return (m * (height ** 2 + width ** 2) / 12, m * (width ** 2 + depth ** 2) / 12, m * (depth ** 2 + height ** 2) / 12)


# Segment table: mass kg, COM in the body frame m, principal inertia (Ixx, Iyy, Izz) kg m^2,
# with the source beside each number.
def segments():
    s = {}
    for name in ("pelvis", "abdomen", "thorax"):
        w, d = TRUNK_BOX[name]
        s[name] = {"mass": mass(name), "inertia": box_inertia(mass(name), w, L[name], d)}
    # Pelvis: COM 0.105 of the segment below L4/L5 (Winter) -> 0.113 m above the hip line.
    s["pelvis"]["com"] = (0.0, L["pelvis"] * (1 - 0.105), 0.0)
    s["pelvis"]["src"] = "Winter T4.1: 0.142 M, COM 0.105 below L4/L5; box inertia"
    # Abdomen: COM 0.44 of the segment below T12/L1 (Winter).
    s["abdomen"]["com"] = (0.0, L["abdomen"] * (1 - 0.44), 0.0)
    s["abdomen"]["src"] = "Winter T4.1: 0.139 M, COM 0.44 below T12/L1; box inertia"
    # Thorax: COM 0.82 of the segment below C7/T1 (Winter).
    s["thorax"]["com"] = (0.0, L["thorax"] * (1 - 0.82), 0.0)
    s["thorax"]["src"] = "Winter T4.1: 0.216 M, COM 0.82 below C7/T1; box inertia"
    # Head+neck: COM at the ear canal (Winter 1.000 from C7/T1), Rg 0.495 (Winter), long 0.312 (de Leva).
    m = mass("head")
    s["head"] = {"mass": m, "com": (0.0, L["head"], 0.0), "inertia": limb_inertia(m, L["head"], 0.495, 0.312),
                 "src": "Winter T4.1: 0.081 M, COM at the ear canal, Rg 0.495; de Leva long Rg 0.312"}
    # Limbs hang along -y: COM fraction from the proximal joint (Winter), Rg (Winter), long Rg (de Leva).
    for name, cf, rg, rl in (("upper_arm", 0.436, 0.322, 0.158), ("forearm", 0.430, 0.303, 0.121),
                             ("thigh", 0.433, 0.323, 0.149), ("shank", 0.433, 0.302, 0.102)):
        m = mass(name)
        s[name] = {"mass": m, "com": (0.0, -cf * L[name], 0.0), "inertia": limb_inertia(m, L[name], rg, rl),
                   "src": f"Winter T4.1: {MASS_FRACTION[name]} M, COM {cf} from proximal, Rg {rg}; de Leva long Rg {rl}"}
    # Hand: de Leva (WJC-DAC3) COM 0.3624, Rg 0.288 (flexion, about z) / 0.235 (about x) / 0.184 (long).
    m, lh = mass("hand"), L["hand"]
    s["hand"] = {"mass": m, "com": (0.0, -0.3624 * lh, 0.0),
                 "inertia": (m * (0.235 * lh) ** 2, m * (0.184 * lh) ** 2, m * (0.288 * lh) ** 2),
                 "src": "Winter T4.1: 0.006 M; de Leva COM 0.3624, Rg 0.288/0.235/0.184"}
    # Foot: de Leva (HEEL-TTIP) COM 0.4415 from the heel, Rg 0.257 (pitch, z) / 0.245 (yaw, y) / 0.124 (roll, x).
    m, lf = mass("foot"), L["foot"]
    s["foot"] = {"mass": m, "com": (0.4415 * lf - HEEL_BEHIND_ANKLE, -L["ankle"] / 2, 0.0),
                 "inertia": (m * (0.124 * lf) ** 2, m * (0.245 * lf) ** 2, m * (0.257 * lf) ** 2),
                 "src": "Winter T4.1: 0.0145 M; de Leva COM 0.4415 from heel, Rg 0.257/0.245/0.124"}
    # Pelvis mass closes the total at exactly M (the fractions sum to 1.000, this only absorbs rounding).
    others = sum(v["mass"] * (1 if k in ("abdomen", "thorax", "head") else 2) for k, v in s.items() if k != "pelvis")
    s["pelvis"]["mass"] = round(M - others, 6)
    return s


def forearm_with_hand(s):
    """The robot's forearm carries the hand (merged rigidly, wrist straight): mass, COM, inertia."""
    fa, ha = s["forearm"], s["hand"]
    hand_com = (0.0, -L["forearm"] + ha["com"][1], 0.0)
    m = fa["mass"] + ha["mass"]
    cy = (fa["mass"] * fa["com"][1] + ha["mass"] * hand_com[1]) / m
    dy_f, dy_h = fa["com"][1] - cy, hand_com[1] - cy
    # Parallel axis theorem about x and z (the offsets are along y).
    shift = fa["mass"] * dy_f ** 2 + ha["mass"] * dy_h ** 2
    I = (fa["inertia"][0] + ha["inertia"][0] + shift, fa["inertia"][1] + ha["inertia"][1],
         fa["inertia"][2] + ha["inertia"][2] + shift)
    return {"mass": round(m, 6), "com": (0.0, cy, 0.0), "inertia": I,
            "src": "forearm + hand of Winter T4.1 / de Leva, merged by the parallel axis theorem"}


# Default servo gains (kp N m/rad, kd N m s/rad, torque limit N m): reference section 4b,
# "suggested for 89.6 kg" [assumed], between Cartwheel BipV3 and DeepMimic humanoid3d.
GAINS = {"waist": (900, 90, 300), "back": (900, 90, 300), "neck": (120, 12, 50), "shoulder": (300, 30, 100),
         "elbow": (200, 20, 80), "wrist": (30, 3, 20), "hip": (900, 90, 300), "knee": (700, 70, 300),
         "ankle": (500, 50, 200)}

# The table gives one set of gains per joint, sized for a joint that moves much of the body. The
# skeleton's ankle drives only its foot (1.3 kg; 0.0137 kg m^2 about the flexion axis through the
# joint, 0.0031 about the inversion axis), and with kd = 50 on both DOFs the foot's damping time
# constants I/kd were 0.27 and 0.06 ms: explicit RK4 at the default 0.5 ms step is stable while
# kd h / I < 2.785 on the real axis, and the inversion had 8.1 (10.3 with the rest of the body
# free), so a toppled skeleton's feet flailed at 13-15 rad/s (issue 5). Lying prone or on its side
# the contacts of the toe or the sole's edge add their own damping to the same inertia (c_n x^2 =
# 48 N m s per toe point at c_n = 1000 N s/m), so the flexion's kd h / I = 1.8 was not enough
# either (pushed over forwards, its ankles flailed at 1.8 rad/s). The skeleton's ankle gains are
# therefore scaled to the foot they drive [assumed]:
# the inversion's kp by the ratio of the inertias (500 -> 113 N m/rad: gains in proportion to the
# driven inertia keep the natural frequency, the scaling of Hodgins & Pollard 1997, "Adapting
# simulated behaviors for new characters"; SimbiconSimbody uses 30, reference section 4a), the
# flexion keeps kp = 500 to hold the body, and both kd critically damp the foot about their axis,
# kd = 2 sqrt(kp I) (zeta = 1): 5.2 and 1.2 N m s/rad. The robot keeps the table's ankle gains
# (its controllers are tuned on them).
FOOT_SCALED_DOFS = {"ankle.flex": False, "ankle.inv": True}  # DOF: kp scaled by the inertia ratio
# Every DOF's kd h / I must stay below this at the default step (RK4's real-axis limit is 2.785;
# the margin is for the contact damping that acts on the same segment).
DEFAULT_TIMESTEP = 0.0005  # s, the world's default step
MAX_DAMPING_STEP_RATIO = 2.0
# The contacts of the segments a DOF drives damp it too: a point at r from the joint adds
# c_n |axis x r|^2 (the full lever arm: the normal may point anywhere). With the characters' scenes'
# c_n = 1000 N s/m the robot's toe and heel add 61 N m s to the ankle's kd = 50 on the foot's
# 0.0137 kg m^2, kd h / I = 4.0 at 0.5 ms: the toes sat 0.4-2.3 mm deep with zero force while a
# spurious velocity, growing and clipped each step, read them as separating (issue 8). Where the sum
# passes MAX_DAMPING_STEP_RATIO the DOF gets an armature, the smallest (rounded up to 1e-3 kg m^2)
# that brings it back: a motor's reflected rotor inertia in a robot, here a numerical regularization
# that adds to the joint's own inertia only (MuJoCo's joint armature serves the same purpose).
CONTACT_DAMPING = 1000.0  # N s/m, c_n of the characters' scenes (biomechanics-and-control.md 4d)

# Joint limits, rad (reference section 2 "suggested sim limit"), with the sign conventions of
# docs/model_format.md: hip and shoulder flexion negative (the paper's thigh angle), knee and elbow
# flexion positive, trunk and neck forward bend positive, ankle dorsiflexion positive.
LIMITS = {
    "waist.flex": (-0.52, 1.22),   # lumbar ext 0.52 / flex 1.22 (Apti 2023 via ref. s2)
    "waist.bend": (-0.63, 0.63),   # lumbar lateral bend (Apti 2023)
    "waist.twist": (-0.67, 0.67),  # lumbar rotation (Apti 2023)
    "back.flex": (-0.35, 0.52),    # [assumed] thoracic flexion, the smaller share of the spine's range
    "neck.flex": (-1.0, 1.0),      # neck flex/ext (Apti 2023)
    "neck.bend": (-0.73, 0.73),
    "neck.twist": (-1.24, 1.24),
    "shoulder.flex": (-3.14, 0.87),  # flexion 3.14 (V) / extension 0.87 (M)
    "shoulder.abd": (-0.52, 3.14),   # cross-body adduction 0.52 / abduction 3.14 (V)
    "shoulder.twist": (-1.57, 1.22),  # external 1.57 / internal 1.22
    "elbow.flex": (-0.05, 2.62),   # flexion 2.62 (R), hard stop just past straight
    "wrist.flex": (-1.22, 1.22),   # extension / flexion 1.22 (R, M)
    "wrist.dev": (-0.61, 0.35),    # ulnar 0.61 / radial 0.35
    "hip.flex": (-2.09, 0.35),     # flexion 2.09 (R) is negative, extension 0.35
    "hip.abd": (-0.44, 0.79),      # adduction 0.44 / abduction 0.79
    "hip.twist": (-0.79, 0.70),    # external 0.79 / internal 0.70
    "knee.flex": (-0.05, 2.27),    # flexion 2.27 (M), hard stop at -0.05
    "ankle.flex": (-0.87, 0.40),   # plantarflexion 0.87 (M) / dorsiflexion 0.40
    "ankle.inv": (-0.35, 0.52),    # eversion 0.35 / inversion 0.52
}
# The robot kneels on its heels with thigh -1.43, knee 2.92 (paper, kneeling post-condition), past the
# human active range: [assumed] its knee folds to 3.0 rad.
ROBOT_KNEE = (-0.05, 3.0)


def side_sign(side):
    return 1.0 if side == "r" else -1.0  # right is +z


# Axes in the joint frame (= world axes in the neutral pose). See docs/model_format.md, sign conventions.
def axes_for(kind, side=None):
    s = side_sign(side) if side else 1.0
    flex_neg = (0, 0, -1)  # about -z: trunk/neck/knee flexion positive, hip/shoulder flexion negative
    return {
        "waist": [flex_neg, (1, 0, 0), (0, 1, 0)],    # flex, bend to the right, twist to the left
        "back": [flex_neg],
        "neck": [flex_neg, (1, 0, 0), (0, 1, 0)],
        "shoulder": [flex_neg, (-s, 0, 0), (0, s, 0)],  # flex (negative forward), abduction, internal rotation
        "elbow": [(0, 0, 1)],                          # flexion positive
        "wrist": [(s, 0, 0), (0, 0, 1)],               # flexion (palm faces the body), radial deviation
        "hip": [flex_neg, (-s, 0, 0), (0, s, 0)],       # flex (negative), abduction, internal rotation
        "knee": [flex_neg],                            # flexion positive
        "ankle": [(0, 0, 1), (s, 0, 0)],               # dorsiflexion, inversion
    }[kind]


DOF_SUFFIX = {"waist": ["flex", "bend", "twist"], "back": ["flex"], "neck": ["flex", "bend", "twist"],
              "shoulder": ["flex", "abd", "twist"], "elbow": ["flex"], "wrist": ["flex", "dev"],
              "hip": ["flex", "abd", "twist"], "knee": ["flex"], "ankle": ["flex", "inv"]}


# ------------------------------------------------------------------------------------------------
# Shapes and contact points

def capsule(length, radius, top=0.0):
    """A capsule hanging from `top` along -y, its end spheres inside the segment."""
    return {"type": "capsule", "radius": radius, "length": max(length - 2 * radius, 0.0),
            "position": (0.0, top - length / 2, 0.0)}


def box(size, centre):
    return {"type": "box", "size": size, "position": centre}


TRUNK_COLLISION = {  # [assumed] narrower than the inertia boxes so hanging arms clear them
    "pelvis": box((0.198, 0.186, 0.30), (0.0, 0.033, 0.0)),   # reaches 0.06 m below the hip line (buttocks)
    "abdomen": box((0.198, 0.144, 0.30), (0.0, 0.072, 0.0)),
    "thorax": box((0.234, 0.279, 0.32), (0.0, 0.1395, 0.0)),
}
RADIUS = {"upper_arm": 0.045, "forearm": 0.04, "thigh": 0.07, "shank": 0.05}
FOOT_BOX = box((L["foot"], L["ankle"], L["foot_width"]),
               (L["foot"] / 2 - HEEL_BEHIND_ANKLE, -L["ankle"] / 2, 0.0))
HAND_BOX = box((0.09, L["hand"], 0.03), (0.0, -L["hand"] / 2, 0.0))
HEAD_SPHERE = {"type": "sphere", "radius": 0.11, "position": (0.01, L["vertex"] - 0.11, 0.0)}
NECK_CAPSULE = {"type": "capsule", "radius": 0.045, "length": 0.05, "position": (0.0, 0.06, 0.0)}


def foot_points(planar):
    heel, toe, sole = -HEEL_BEHIND_ANKLE, L["foot"] - HEEL_BEHIND_ANKLE, -L["ankle"]
    if planar:  # one heel and one toe, the same on both feet
        return {"heel": (heel, sole, 0.0), "toe": (toe, sole, 0.0)}
    w = L["foot_width"] / 2
    return {"heel_in": (heel, sole, -w), "heel_out": (heel, sole, w),
            "toe_in": (toe, sole, -w), "toe_out": (toe, sole, w)}


def body_origins(joints):
    """Body frame origins in the neutral pose (every frame world-aligned), root at 0."""
    origins = {}
    for j in joints:  # parents come first
        parent = origins.get(j.get("parent"), (0.0, 0.0, 0.0))
        p = j.get("position", (0.0, 0.0, 0.0))
        origins[j["child"]] = tuple(a + b for a, b in zip(parent, p))
    return origins


def bodies_below(joints, joint):
    """The names of the bodies a joint moves: its child and everything under it."""
    below, frontier = set(), [joint["child"]]
    while frontier:
        name = frontier.pop()
        below.add(name)
        frontier += [j["child"] for j in joints if j.get("parent") == name]
    return below


def lever_arm_squared(joints, joint, axis):
    """A function (body name, point in its frame) -> |a x r|^2 in the neutral pose, r from the
    joint centre, a the unit `axis`: the squared distance of the point from the DOF's axis."""
    origins = body_origins(joints)
    centre = origins[joint["child"]]
    n = sum(x * x for x in axis) ** 0.5
    a = [x / n for x in axis]

    def squared(name, point):
        r = [o + c - p for o, c, p in zip(origins[name], point, centre)]
        cross = (r[1] * a[2] - r[2] * a[1], r[2] * a[0] - r[0] * a[2], r[0] * a[1] - r[1] * a[0])
        return sum(x * x for x in cross)

    return squared, a


def driven_inertia(bodies, joints, joint, axis):
    """Inertia (kg m^2) that a DOF of `joint` drives in the neutral pose: the bodies below the
    joint as one rigid body, about `axis` through the joint centre (the DOF's diagonal entry of
    the CRBA joint-space inertia with the parent held)."""
    by_name = {b["name"]: b for b in bodies}
    squared, a = lever_arm_squared(joints, joint, axis)
    total = 0.0
    for name in bodies_below(joints, joint):
        b = by_name[name]
        # Principal axes are the body (= world) axes; parallel axis theorem for the offset.
        total += sum(I * x * x for I, x in zip(b["inertia"], a)) + b["mass"] * squared(name, b["com"])
    return total


def scale_gains_to_inertia(bodies, joints):
    """Per-DOF kp, kd for FOOT_SCALED_DOFS (see there), from the joint's flexion gains."""
    for j in joints:
        for k, d in enumerate(j.get("dofs", [])):
            key = f"{j.get('kind')}.{d['name'].split('.', 1)[1]}"
            if key not in FOOT_SCALED_DOFS:
                continue
            I = driven_inertia(bodies, joints, j, j["axes"][k])
            kp = j["kp"] * I / driven_inertia(bodies, joints, j, j["axes"][0]) if FOOT_SCALED_DOFS[key] else j["kp"]
            if kp != j["kp"]:
                d["kp"] = round(kp)
            d["kd"] = round(2.0 * (round(kp) * I) ** 0.5, 2)  # zeta = 1 on the driven inertia


def contact_damping(bodies, joints, joint, axis):
    """c_n sum |axis x r|^2 over the contact points of the bodies below `joint` (neutral pose)."""
    by_name = {b["name"]: b for b in bodies}
    squared, _ = lever_arm_squared(joints, joint, axis)
    return sum(CONTACT_DAMPING * squared(name, point)
               for name in bodies_below(joints, joint) for point in by_name[name]["contact_points"].values())


def damping_step_ratio(bodies, joints, j, k, h=DEFAULT_TIMESTEP):
    """(kd + contact damping) h / (I_driven + armature) of DOF k of joint j."""
    d = j["dofs"][k]
    damping = d.get("kd", j["kd"]) + contact_damping(bodies, joints, j, j["axes"][k])
    return damping * h / (driven_inertia(bodies, joints, j, j["axes"][k]) + d.get("armature", 0.0))


def add_armature(bodies, joints, h=DEFAULT_TIMESTEP):
    """The smallest armature (1e-3 kg m^2 steps) keeping each DOF under MAX_DAMPING_STEP_RATIO."""
    for j in joints:
        if "axes" not in j:
            continue
        for k, d in enumerate(j["dofs"]):
            if damping_step_ratio(bodies, joints, j, k, h) < MAX_DAMPING_STEP_RATIO:
                continue
            damping = d.get("kd", j["kd"]) + contact_damping(bodies, joints, j, j["axes"][k])
            needed = damping * h / MAX_DAMPING_STEP_RATIO - driven_inertia(bodies, joints, j, j["axes"][k])
            d["armature"] = math.ceil(needed * 1000.0 + 1e-9) / 1000.0


def largest_damping_step_ratio(bodies, joints, h=DEFAULT_TIMESTEP):
    """max over the servoed DOFs of (kd + contact damping) h / (I_driven + armature), and its name."""
    worst = (0.0, "")
    for j in joints:
        if "axes" not in j:
            continue
        for k, d in enumerate(j["dofs"]):
            worst = max(worst, (damping_step_ratio(bodies, joints, j, k, h), d["name"]))
    return worst


def lateral(side, planar, z):
    """A lateral offset: outward for the side (left is -z); 0 for the robot's contact points."""
    return 0.0 if planar else side_sign(side) * z


# ------------------------------------------------------------------------------------------------
# Model building

def build(planar):
    s = segments()
    bodies, joints = [], []
    mesh_dir = "../meshes/human"

    def body(name, seg, collision, points, mesh):
        d = dict(s[seg]) if isinstance(seg, str) else seg
        bodies.append({"name": name, "mass": d["mass"], "com": d["com"], "inertia": d["inertia"], "src": d["src"],
                       "collision": collision, "visual": [{"type": "mesh", "mesh": f"{mesh_dir}/{mesh}.glb"}],
                       "contact_points": points})

    def joint(name, kind, parent, child, position, side=None, limits=None):
        n = 1 if planar else len(DOF_SUFFIX[kind])
        kp, kd, tau = GAINS[kind]
        dofs = []
        for k, suffix in enumerate(DOF_SUFFIX[kind][:n]):
            lo, hi = limits if limits else LIMITS[f"{kind}.{suffix}"]
            dofs.append({"name": f"{name}.{suffix}", "lower": lo, "upper": hi})
        axes = axes_for(kind, side)[:n]
        jtype = "revolute" if n == 1 else f"rot{n}"
        joints.append({"name": name, "kind": kind, "type": jtype, "parent": parent, "child": child,
                       "position": position, "axes": axes, "kp": kp, "kd": kd, "torque_limit": tau, "dofs": dofs})

    # Trunk and head.
    pelvis_points = {"seat_l": (-0.08, -0.06, -0.07), "seat_r": (-0.08, -0.06, 0.07),
                     "hip_l": (0.0, 0.0, -0.15), "hip_r": (0.0, 0.0, 0.15), "front": (0.099, 0.06, 0.0)}
    if planar:
        pelvis_points = {"seat": (-0.08, -0.06, 0.0), "front": (0.099, 0.06, 0.0)}
    body("pelvis", "pelvis", [TRUNK_COLLISION["pelvis"]], pelvis_points, "pelvis")
    body("abdomen", "abdomen", [TRUNK_COLLISION["abdomen"]],
         {"rear": (-0.099, 0.072, 0.0), "front": (0.099, 0.072, 0.0)}, "abdomen")
    thorax_points = {"rear_low": (-0.117, 0.06, 0.0), "rear_high": (-0.117, 0.22, 0.0), "chest": (0.117, 0.15, 0.0)}
    body("thorax", "thorax", [TRUNK_COLLISION["thorax"]], thorax_points, "thorax")
    top = L["vertex"]
    head_points = {"top": (0.01, top, 0.0), "back": (-0.10, top - 0.11, 0.0), "face": (0.12, top - 0.11, 0.0)}
    if not planar:
        head_points.update({"left": (0.01, top - 0.11, -0.11), "right": (0.01, top - 0.11, 0.11)})
    body("head", "head", [HEAD_SPHERE, NECK_CAPSULE], head_points, "head")

    root = {"name": "root", "type": "planar" if planar else "free", "child": "pelvis"}
    if planar:
        root["dofs"] = [{"name": "root.x"}, {"name": "root.y"}, {"name": "root.pitch"}]
    else:
        # The simulator's free-joint velocity is the body twist [omega; v]: angular DOFs first.
        root["dofs"] = [{"name": f"root.{a}"} for a in ("rx", "ry", "rz", "tx", "ty", "tz")]
    for d in root["dofs"]:
        d.update({"kp": 0, "kd": 0, "torque_limit": 0})  # unactuated
    joints.append(root)
    joint("waist", "waist", "pelvis", "abdomen", (0.0, L["pelvis"], 0.0))
    joint("back", "back", "abdomen", "thorax", (0.0, L["abdomen"], 0.0))
    joint("neck", "neck", "thorax", "head", (0.0, L["thorax"], 0.0))

    # Arms: shoulder at 0.818 H, inside the thorax.
    shoulder_y = (LEVEL["shoulder"] - LEVEL["T12L1"]) * H
    for side in ("l", "r"):
        z = side_sign(side)
        sh_z = z * SHOULDER_HALF_WIDTH
        body(f"upper_arm_{side}", "upper_arm", [capsule(L["upper_arm"], RADIUS["upper_arm"])],
             {"shoulder": (0.0, 0.04, lateral(side, planar, 0.04))}, "upper_arm")
        joint(f"shoulder_{side}", "shoulder", "thorax", f"upper_arm_{side}", (0.0, shoulder_y, sh_z), side)
        elbow_points = {"elbow": (-0.04, 0.0, 0.0)}
        if planar:
            # Forearm + hand: one body, its hand points where the skeleton's hand has them.
            fh = forearm_with_hand(s)
            hand_top = -L["forearm"]
            hand = dict(HAND_BOX)
            hand["position"] = (0.0, hand_top - L["hand"] / 2, 0.0)
            body(f"forearm_{side}", fh, [capsule(L["forearm"], RADIUS["forearm"]), hand],
                 {**elbow_points, "palm": (0.0, hand_top - 0.08, 0.0), "fingers": (0.0, hand_top - L["hand"], 0.0)},
                 "forearm_hand")
        else:
            body(f"forearm_{side}", "forearm", [capsule(L["forearm"], RADIUS["forearm"])], elbow_points, "forearm")
        joint(f"elbow_{side}", "elbow", f"upper_arm_{side}", f"forearm_{side}", (0.0, -L["upper_arm"], 0.0), side)
        if not planar:
            body(f"hand_{side}", "hand", [HAND_BOX], {"palm": (0.0, -0.08, 0.0), "fingers": (0.0, -L["hand"], 0.0)}, "hand")
            joint(f"wrist_{side}", "wrist", f"forearm_{side}", f"hand_{side}", (0.0, -L["forearm"], 0.0), side)

    # Legs: hips at 0.530 H, soles at y = 0 when the pelvis frame is at 0.530 H.
    for side in ("l", "r"):
        z = side_sign(side)
        body(f"thigh_{side}", "thigh", [capsule(L["thigh"], RADIUS["thigh"])],
             {"side": (0.0, -0.15, lateral(side, planar, 0.07))}, "thigh")
        joint(f"hip_{side}", "hip", "pelvis", f"thigh_{side}", (0.0, 0.0, z * HIP_HALF_WIDTH), side)
        body(f"shank_{side}", "shank", [capsule(L["shank"], RADIUS["shank"])],
             {"knee": (0.05, -0.02, 0.0), "shin": (0.05, -0.2, 0.0)}, "shank")
        joint(f"knee_{side}", "knee", f"thigh_{side}", f"shank_{side}", (0.0, -L["thigh"], 0.0), side,
              ROBOT_KNEE if planar else None)
        body(f"foot_{side}", "foot", [FOOT_BOX], foot_points(planar), "foot")
        joint(f"ankle_{side}", "ankle", f"shank_{side}", f"foot_{side}", (0.0, -L["shank"], 0.0), side)

    if not planar:
        scale_gains_to_inertia(bodies, joints)
    add_armature(bodies, joints)

    hands = ["forearm_l", "forearm_r"] if planar else ["hand_l", "hand_r"]
    groups = {
        "feet": ["foot_l", "foot_r"],
        "hands": {"bodies": hands, "points": [f"{b}.{p}" for b in hands for p in ("palm", "fingers")]},
        "knees": {"bodies": ["shank_l", "shank_r"], "points": ["shank_l.knee", "shank_r.knee"]},
        "elbows": {"bodies": ["forearm_l", "forearm_r"], "points": ["forearm_l.elbow", "forearm_r.elbow"]},
        "head": ["head"],
        "pelvis": ["pelvis"],
        "thighs": ["thigh_l", "thigh_r"],
        "back": {"bodies": ["abdomen", "thorax"], "points": ["abdomen.rear", "thorax.rear_low", "thorax.rear_high"]},
        "shoulders": ["upper_arm_l", "upper_arm_r"],
    }
    return bodies, joints, groups


# ------------------------------------------------------------------------------------------------
# YAML writing (by hand, so that comments and the layout stay readable)

def f(x):
    r = f"{x:.6g}"
    return "0" if r in ("-0", "0") else r


def vec(v):
    return "[" + ", ".join(f(x) for x in v) + "]"


def shape_yaml(sh):
    parts = [f"type: {sh['type']}"]
    for key in ("radius", "length"):
        if key in sh:
            parts.append(f"{key}: {f(sh[key])}")
    if "size" in sh:
        parts.append(f"size: {vec(sh['size'])}")
    if "mesh" in sh:
        parts.append(f"mesh: {sh['mesh']}")
    if "position" in sh and any(sh["position"]):
        parts.append(f"position: {vec(sh['position'])}")
    return "{" + ", ".join(parts) + "}"


def to_yaml(name, description, bodies, joints, groups, root_height):
    out = ["# " + line for line in textwrap.wrap(description, 98)]
    out += [
           "# Generated by assets/models/make_characters.py -- edit that script, then rerun it.",
           "# Format: docs/model_format.md. SI units; y up; the character faces +x, its right is +z.",
           "# Body frames sit at their joints and are world-aligned in the neutral pose (standing, q = 0).",
           f"name: {name}",
           f"# The pelvis frame (midpoint of the hip joint centres, 0.530 H, Winter Fig. 4.1) stands at this",
           f"# height when the soles are on y = 0.",
           f"standing_root_height: {f(root_height)}",
           "", "bodies:"]
    for b in bodies:
        out.append(f"  - name: {b['name']}")
        out.append(f"    mass: {b['mass']:.6f}  # {b['src']}")
        out.append(f"    com: {vec(b['com'])}")
        out.append(f"    inertia: {vec(b['inertia'])}  # principal Ixx (roll), Iyy (long axis / yaw), Izz (pitch)")
        out.append("    collision:")
        out += [f"      - {shape_yaml(sh)}" for sh in b["collision"]]
        out.append("    visual:")
        out += [f"      - {shape_yaml(sh)}" for sh in b["visual"]]
        if b["contact_points"]:
            out.append("    contact_points:")
            out += [f"      {k}: {vec(v)}" for k, v in b["contact_points"].items()]
    out += ["", "joints:"]
    for j in joints:
        out.append(f"  - name: {j['name']}")
        out.append(f"    type: {j['type']}")
        if "parent" in j:
            out.append(f"    parent: {j['parent']}")
        out.append(f"    child: {j['child']}")
        if "position" in j and any(j["position"]):
            out.append(f"    position: {vec(j['position'])}")
        if "axes" in j:
            if len(j["axes"]) == 1:
                out.append(f"    axis: {vec(j['axes'][0])}")
            else:
                out.append(f"    axes: [{', '.join(vec(a) for a in j['axes'])}]")
        for key in ("kp", "kd", "torque_limit"):
            if key in j:
                out.append(f"    {key}: {f(j[key])}")
        out.append("    dofs:")
        for d in j["dofs"]:
            parts = [f"name: {d['name']}"] + [f"{k}: {f(d[k])}" for k in ("lower", "upper", "kp", "kd", "torque_limit", "armature") if k in d]
            out.append("      - {" + ", ".join(parts) + "}")
    out += ["", "groups:"]
    for g, v in groups.items():
        if isinstance(v, list):
            out.append(f"  {g}: [{', '.join(v)}]")
        else:
            out.append(f"  {g}: {{bodies: [{', '.join(v['bodies'])}], points: [{', '.join(v['points'])}]}}")
    return "\n".join(out) + "\n"


ROBOT_DESCRIPTION = ("The 16-DOF planar 'Terminator' robot of The Virtual Stuntman (Faloutsos et al. 2001): "
                     "planar root (x, y, pitch) + 13 hinges about z (layout P1: waist, back, neck, "
                     "2 x shoulder, elbow, hip, knee, ankle). 89.57 kg; hands merged into the forearms.")
SKELETON_DESCRIPTION = ("The 37-DOF skeleton of The Virtual Stuntman (Faloutsos et al. 2001): free root (6) + 31 "
                        "rotational DOFs on 16 bodies (layout A: waist rot3, back revolute, neck rot3, shoulders "
                        "rot3, elbows revolute, wrists rot2, hips rot3, knees revolute, ankles rot2). 89.57 kg.")
STANDING_ROOT_HEIGHT = LEVEL["hip"] * H  # 0.954 m


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for name, planar, text in (("robot", True, ROBOT_DESCRIPTION), ("skeleton", False, SKELETON_DESCRIPTION)):
        bodies, joints, groups = build(planar)
        total = sum(b["mass"] for b in bodies)
        assert abs(total - M) < 1e-9, total
        ratio, dof = largest_damping_step_ratio(bodies, joints)
        assert ratio < MAX_DAMPING_STEP_RATIO, f"{name}: (kd + c) h / I = {ratio:.2f} on {dof} at h = {DEFAULT_TIMESTEP} s"
        with open(os.path.join(here, f"{name}.yaml"), "w") as out:
            out.write(to_yaml(name, text, bodies, joints, groups, STANDING_ROOT_HEIGHT))
        print(f"{name}.yaml: {len(bodies)} bodies, total mass {total:.6f} kg, "
              f"largest (kd + c) h / (I + armature) {ratio:.2f} ({dof}, h = {DEFAULT_TIMESTEP} s); armature on " +
              (", ".join(f"{d['name']} {d['armature']}" for j in joints for d in j.get("dofs", []) if "armature" in d)
               or "no DOF"))


if __name__ == "__main__":
    main()
