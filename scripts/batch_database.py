#!/usr/bin/env python3
"""A motion database for batch tests and benchmarks, generated from a fixed seed (never committed).

    scripts/batch_database.py OUT_DIR [--scenarios N] [--seed S] [--shared SHARED_DIR] [--no-malformed]

OUT_DIR/ receives N scenario files (the bundled scenarios/data/*.json with random perturbations:
keyframe angles, timing, subject height), links to the shared real captures (two BVH, one KIT
MMM XML), and 12 malformed files (truncated, garbage, wrong structure), each one item for
`mmmsim batch`. Same seed, same files, byte for byte.
"""
import argparse
import copy
import json
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIOS = os.path.join(HERE, "..", "scenarios", "data")
REAL = ["bvh/cmu_131_01.bvh", "bvh/threejs_pirouette.bvh", "mmm/kitml_00001_mmm.xml"]


def perturbed(base, rng, index):
    s = copy.deepcopy(base)
    s["name"] = "%s_%03d" % (base["name"], index)
    s["expect"] = {"verdict": "pass"}  # required by the format; `check` does not read it
    sigma_deg = rng.choice([0.5, 2.0, 8.0, 25.0])
    time_scale = rng.uniform(0.6, 1.0)  # short items; some fast enough to break velocity limits
    s["rate_hz"] = rng.choice([25, 50])
    s["subject_height_mm"] = round(base.get("subject_height_mm", 1750) * rng.uniform(0.9, 1.1))
    for k in s["keyframes"]:
        k["t_ms"] = 40 * round(k["t_ms"] * time_scale / 40)  # on the 25 and 50 Hz grids
        for joint, angles in k["pose"].items():
            k["pose"][joint] = [round(a + rng.gauss(0.0, sigma_deg), 3) for a in angles]
    return s


def malformed(out, shared, rng):
    wave = open(os.path.join(SCENARIOS, "wave.json"), encoding="utf-8").read()
    cmu = open(os.path.join(shared, "data", "external", "bvh", "cmu_131_01.bvh"), encoding="utf-8").read()
    bad_joint = json.loads(wave)
    bad_joint["keyframes"][1]["pose"]["XX"] = [1, 2, 3]
    bad_type = json.loads(wave)
    bad_type["keyframes"] = "none"
    files = {
        "bad_truncated.json": wave[:300],
        "bad_unknown_joint.json": json.dumps(bad_joint),
        "bad_keyframes_type.json": json.dumps(bad_type),
        "bad_binary.json": bytes(rng.randrange(256) for _ in range(512)),
        "bad_garbage.bvh": "garbage\n",
        "bad_cut_hierarchy.bvh": "\n".join(cmu.splitlines()[:40]) + "\n",
        "bad_empty.xml": "",
        "bad_unclosed.xml": "<MMM><Motion name='x'>\n",
        "bad_columns.txt": "0 1 2 3 4\n10 1 2 3 4\n",
        "bad_words.txt": "hello world\n",
    }
    for name, data in files.items():
        mode = "wb" if isinstance(data, bytes) else "w"
        with open(os.path.join(out, name), mode) as f:
            f.write(data)
    # Real files that are not motions the checker takes: the MMM model itself, and C3D markers.
    os.symlink(os.path.join(shared, "data", "external", "mmm", "mmm.xml"), os.path.join(out, "bad_model_not_motion.xml"))
    os.symlink(os.path.join(shared, "data", "external", "c3d", "cmu_01_01.c3d"), os.path.join(out, "bad_markers.c3d"))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out")
    p.add_argument("--scenarios", type=int, default=185)
    p.add_argument("--seed", type=int, default=19)
    p.add_argument("--shared", default=os.path.join(HERE, "..", "..", "shared"))
    p.add_argument("--no-real", action="store_true", help="without the shared real captures")
    p.add_argument("--no-malformed", action="store_true")
    a = p.parse_args()
    rng = random.Random(a.seed)
    os.makedirs(a.out, exist_ok=True)
    bases = [json.load(open(os.path.join(SCENARIOS, n), encoding="utf-8")) for n in sorted(os.listdir(SCENARIOS)) if n.endswith(".json")]
    for i in range(a.scenarios):
        s = perturbed(bases[i % len(bases)], rng, i)
        with open(os.path.join(a.out, s["name"] + ".json"), "w", encoding="utf-8") as f:
            json.dump(s, f, indent=1)
    if not a.no_real:
        for r in REAL:
            src = os.path.join(a.shared, "data", "external", r)
            if not os.path.exists(src):
                sys.exit("batch_database.py: missing shared capture " + src)
            os.symlink(os.path.abspath(src), os.path.join(a.out, "real_" + os.path.basename(r)))
    if not a.no_malformed:
        malformed(a.out, a.shared, rng)


if __name__ == "__main__":
    main()
