#!/usr/bin/env python3
"""Writes the bad-input corpus (tests/data/bad/KIND/*) and its manifest.tsv.

Each case is (kind, name, bytes, expected substring of the error message
beside the file's name). tests/cli/test_bad_corpus.cpp runs every file
through the CLI command that reads its kind (README.md). Run this script
again after changing a case; the files are committed, the script is how
they were made.
"""
import copy
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
cases = []


def case(kind, name, data, field):
    if isinstance(data, str):
        data = data.encode()
    cases.append((kind, name, data, field))


def nest(depth, open_="[", close="]", inner="1"):
    return open_ * depth + inner + close * depth


# ---- config TOML: quadevo evolve --config FILE --out DIR
C = "config"
case(C, "truncated.toml", "[bp]\nindividuals = ", ":2:")
case(C, "wrong_type.toml", '[bp]\nindividuals = "ten"\n', "bp.individuals")
case(C, "float_for_int.toml", "[bp]\nindividuals = 2.5\n", "bp.individuals")
case(C, "out_of_range.toml", "[bp]\ngenerations = -1\n", "bp.generations")
case(C, "workers_too_many.toml", "workers = 5000\n", "workers")
case(C, "unknown_key.toml", "[bp]\nindividualz = 3\n", "bp.individualz")
case(C, "unknown_section.toml", "[bq]\nindividuals = 3\n", "bq")
case(C, "section_as_value.toml", "bp = 3\n", "bp")
case(C, "nan.toml", "[cpg]\ntau = nan\n", "cpg.tau")
case(C, "inf.toml", "[fitness]\nalpha1 = inf\n", "fitness.alpha1")
case(C, "minus_inf.toml", "[fitness]\nupsilon = -inf\n", "fitness.upsilon")
case(C, "integer_overflow.toml", "seed = 99999999999999999999\n", ":1:")
case(C, "huge_array.toml", "[world]\nterrain = [" + ",".join(["1"] * 100000) + "]\n", "world.terrain")
case(C, "deep_nesting.toml", "[bp]\nindividuals = " + nest(100000) + "\n", ":2:")
case(C, "deep_tables.toml", "".join("[" + ".".join(["a"] * d) + "]\n" for d in range(1, 300)), "a")
case(C, "invalid_utf8_string.toml", b'[world]\nterrain = "fl\xffat"\n', ":2:")
case(C, "invalid_utf8_comment.toml", b"# caf\xc3\x28\nseed = 1\n", ":1:")
case(C, "duplicate_key.toml", "seed = 1\nseed = 2\n", "seed")
case(C, "duplicate_table.toml", "[bp]\nindividuals = 2\n[bp]\nclones = 2\n", "bp")
case(C, "joints_min_above_max.toml", "[genome]\njoints_min = 3\njoints_max = 2\n", "genome.joints_max")
case(C, "weight_min_above_max.toml", "[genome]\nweight_min = 3.0\nweight_max = 1.0\n", "genome.weight_max")
case(C, "episode_shorter_than_sample.toml", "[episode]\nseconds = 0.2\ncontrol_dt = 0.5\n", "episode.seconds")
case(C, "bad_terrain.toml", '[world]\nterrain = "lava"\n', "world.terrain")
case(C, "bad_terrain_friction.toml", '[world]\nterrain = "flat+friction=0"\n', "world.terrain")
case(C, "bad_engine.toml", '[episode]\nengine = "bullet"\n', "episode.engine")
case(C, "bool_as_int.toml", "[bp]\nphenotype_cache = 1\n", "bp.phenotype_cache")
case(C, "date_for_seed.toml", "seed = 1979-05-27\n", "seed")
case(C, "missing_robot_file.toml", '[world]\nrobot = "/nonexistent/quadevo/robot.toml"\n', "world.robot")
case(C, "embedded_robot_bad.toml", "[robot.torso]\nmass = -1.0\n", "torso.mass")
case(C, "embedded_robot_not_table.toml", "robot = 3\n", "robot")
case(C, "nul_byte.toml", b"seed = 1\x00\n", ":1:")
case(C, "binary_garbage.toml", bytes(range(256)) * 4, ":1:")

# ---- robot TOML: quadevo simulate GENOME --robot FILE --trace OUT
R = "robot"
case(R, "truncated.toml", "[torso]\nsize = [0.4, 0.24", ":2:")
case(R, "mass_string.toml", '[torso]\nmass = "heavy"\n', "torso.mass")
case(R, "mass_huge.toml", "[torso]\nmass = 1e308\n", "torso.mass")
case(R, "mass_negative.toml", "[thigh]\nmass = -0.35\n", "thigh.mass")
case(R, "mass_nan.toml", "[shank]\nmass = nan\n", "shank.mass")
case(R, "mass_integer_not_a_double.toml", "[torso]\nmass = 4444444444444444440\n", "torso.mass")  # fuzz_robot: was "bad optional access"
case(R, "length_inf.toml", "[thigh]\nlength = inf\n", "thigh.length")
case(R, "size_short.toml", "[torso]\nsize = [0.4, 0.24]\n", "torso.size")
case(R, "size_huge_array.toml", "[torso]\nsize = [" + ",".join(["0.1"] * 100000) + "]\n", "torso.size")
case(R, "size_element_string.toml", '[torso]\nsize = [0.4, "wide", 0.08]\n', "torso.size[1]")
case(R, "size_nested.toml", "[torso]\nsize = " + nest(200, inner="0.1") + "\n", "torso.size")
case(R, "unknown_key.toml", '[torso]\ncolour = "red"\n', "torso.colour")
case(R, "unknown_section.toml", "[tail]\nlength = 0.3\n", "tail")
case(R, "duplicate_key.toml", "[torso]\nmass = 3.0\nmass = 4.0\n", "mass")
case(R, "invalid_utf8_name.toml", b'name = "qu\xe9d"\n', ":1:")
case(R, "limits_reversed.toml", "[limits]\nhip_y = [0.7, -0.5]\n", "limits.hip_y")
case(R, "stance_outside_limits.toml", "[stance]\nknee = 3.0\n", "stance.knee")
case(R, "contacts_zero.toml", "[contact]\nmax_contacts = 0\n", "contact.max_contacts")
case(R, "servo_kp_zero.toml", "[servo]\nkp = 0.0\n", "servo.kp")
case(R, "hip_offset_huge.toml", "[hip]\noffset = [1e9, 0.1, -0.04]\n", "hip.offset[0]")
case(R, "name_integer.toml", "name = 5\n", "name")
case(R, "section_as_value.toml", "torso = 3.0\n", "torso")

# ---- genome JSON: quadevo simulate FILE --trace OUT
G = "genome"
neuron = {"op": "+", "motor": [{"leg": "same", "joint": 0, "neuron": 1, "weight": 1.0}],
          "sensory": [{"source": "pitch", "weight": 0.5}]}
good = {"format": "quadevo-genome", "version": 1,
        "joints": [{"neurons": [copy.deepcopy(neuron), {"op": "-", "motor": [], "sensory": []}]}]}


def genome_with(edit):
    g = copy.deepcopy(good)
    edit(g)
    return json.dumps(g, indent=1)


def set_motor(key, value):
    return lambda g: g["joints"][0]["neurons"][0]["motor"][0].__setitem__(key, value)


M0 = "joints[0].neurons[0].motor[0]"
case(G, "truncated.json", json.dumps(good)[:60], "valid JSON")
case(G, "empty.json", "", "valid JSON")
case(G, "not_json.json", "format = quadevo-genome\n", "valid JSON")
case(G, "root_array.json", "[]", "(root)")
case(G, "wrong_format.json", genome_with(lambda g: g.__setitem__("format", "quadevo-library")), "format")
case(G, "wrong_version.json", genome_with(lambda g: g.__setitem__("version", 2)), "version")
case(G, "missing_joints.json", genome_with(lambda g: g.pop("joints")), "joints")
case(G, "joints_object.json", genome_with(lambda g: g.__setitem__("joints", {})), "joints")
case(G, "unknown_key.json", genome_with(lambda g: g.__setitem__("colour", "red")), "colour")
case(G, "weight_string.json", genome_with(set_motor("weight", "heavy")), M0 + ".weight")
case(G, "weight_huge.json", genome_with(set_motor("weight", 1e300)), M0 + ".weight")
case(G, "weight_overflow.json", genome_with(set_motor("weight", 1.0)).replace('"weight": 1.0', '"weight": 1e400'), "number overflow")
case(G, "weight_nan.json", genome_with(set_motor("weight", 1.0)).replace('"weight": 1.0', '"weight": NaN'), "valid JSON")
case(G, "joint_out_of_range.json", genome_with(set_motor("joint", 7)), M0 + ".joint")
case(G, "joint_negative.json", genome_with(set_motor("joint", -1)), M0 + ".joint")
case(G, "joint_float.json", genome_with(set_motor("joint", 0.5)), M0 + ".joint")
case(G, "neuron_out_of_range.json", genome_with(set_motor("neuron", 2)), M0 + ".neuron")
case(G, "neuron_huge.json", genome_with(set_motor("neuron", 2 ** 40)), M0 + ".neuron")
case(G, "self_synapse.json", genome_with(set_motor("neuron", 0)), M0)
case(G, "leg_unknown.json", genome_with(set_motor("leg", "middle")), M0 + ".leg")
case(G, "op_unknown.json", genome_with(lambda g: g["joints"][0]["neurons"][0].__setitem__("op", "*")), "joints[0].neurons[0].op")
case(G, "sensor_unknown.json",
     genome_with(lambda g: g["joints"][0]["neurons"][0]["sensory"][0].__setitem__("source", "gps")),
     "joints[0].neurons[0].sensory[0].source")
case(G, "no_joints.json", genome_with(lambda g: g.__setitem__("joints", [])), "joints")
case(G, "five_joints.json", genome_with(lambda g: g.__setitem__("joints", [copy.deepcopy(g["joints"][0]) for _ in range(5)])), "joints")
case(G, "joint_without_neurons.json", genome_with(lambda g: g["joints"][0].__setitem__("neurons", [])), "joints[0]")
case(G, "huge_neuron_array.json",
     genome_with(lambda g: g["joints"][0].__setitem__("neurons", [{"op": "0"}] * 10000)).replace("\n", ""), "joints[0]")
case(G, "duplicate_key.json",
     genome_with(set_motor("weight", 1.0)).replace('"weight": 1.0', '"weight": 1.0, "weight": 2.0'), M0 + ".weight")
case(G, "deep_nesting.json", '{"format": "quadevo-genome", "version": 1, "joints": ' + nest(100000, inner="") + "}", "joints[0]")
case(G, "deep_nesting_format.json", '{"format": ' + nest(100000, inner="") + "}", "format")
case(G, "deep_nesting_meta.json", genome_with(lambda g: g.__setitem__("meta", {})).replace('"meta": {}', '"meta": ' + nest(100000, "{\"a\":", "}", "1")), "meta")
case(G, "invalid_utf8.json", genome_with(set_motor("leg", "LEG")).encode().replace(b"LEG", b"sa\xffme"), "valid JSON")
case(G, "motor_not_object.json", genome_with(lambda g: g["joints"][0]["neurons"][0]["motor"].__setitem__(0, 3)), M0)
case(G, "duplicate_motor_source.json",
     genome_with(lambda g: g["joints"][0]["neurons"][0]["motor"].append(dict(g["joints"][0]["neurons"][0]["motor"][0]))),
     "joints[0].neurons[0].motor[1]")

# ---- library JSON: quadevo adapt FILE --terrain flat --seconds 0.2 --trace OUT
L = "library"
lib = {"format": "quadevo-controller-library", "version": 1,
       "entries": [{"label": "flat", "genome": good,
                    "cpg": {"tau": 0.05, "tau_adapt": 0.6, "b": 2.5, "u0": 1.0, "tau_f": 1.0, "substeps": 4,
                            "joint_gain": 0.5, "hip_y_fallback_gain": 0.5}}]}


def library_with(edit):
    l = copy.deepcopy(lib)
    edit(l)
    return json.dumps(l, indent=1)


E0 = "entries[0]"
case(L, "truncated.json", json.dumps(lib)[:80], "valid JSON")
case(L, "wrong_format.json", library_with(lambda l: l.__setitem__("format", "quadevo-genome")), "format")
case(L, "wrong_version.json", library_with(lambda l: l.__setitem__("version", 3)), "version")
case(L, "entries_object.json", library_with(lambda l: l.__setitem__("entries", {})), "entries")
case(L, "missing_label.json", library_with(lambda l: l["entries"][0].pop("label")), E0 + ".label")
case(L, "label_unknown_terrain.json", library_with(lambda l: l["entries"][0].__setitem__("label", "lava")), E0 + ".label")
case(L, "genome_and_file.json", library_with(lambda l: l["entries"][0].__setitem__("genome_file", "x.json")), E0)
case(L, "genome_file_missing.json",
     library_with(lambda l: (l["entries"][0].pop("genome"), l["entries"][0].__setitem__("genome_file", "no-such-genome.json"))),
     E0 + ".genome_file")
case(L, "cpg_tau_negative.json", library_with(lambda l: l["entries"][0]["cpg"].__setitem__("tau", -1)), E0 + ".cpg.tau")
case(L, "cpg_substeps_huge.json", library_with(lambda l: l["entries"][0]["cpg"].__setitem__("substeps", 10 ** 6)), E0 + ".cpg.substeps")
case(L, "cpg_coupling_number.json", library_with(lambda l: l["entries"][0]["cpg"].__setitem__("coupling", 5)), E0 + ".cpg.coupling")
case(L, "duplicate_label.json", library_with(lambda l: l["entries"].append(copy.deepcopy(l["entries"][0]))), "entries[1].label")
case(L, "duplicate_key.json", library_with(lambda l: None).replace('"version": 1', '"version": 1, "version": 1'), "version")
case(L, "unknown_key.json", library_with(lambda l: l["entries"][0].__setitem__("colour", "red")), E0 + ".colour")
case(L, "genome_impossible.json",
     library_with(lambda l: l["entries"][0]["genome"]["joints"][0]["neurons"][0]["motor"][0].__setitem__("joint", 9)),
     E0 + ".genome")
case(L, "invalid_utf8.json", library_with(lambda l: l["entries"][0].__setitem__("label", "FLAT")).encode().replace(b"FLAT", b"fl\xc0at"), "valid JSON")
case(L, "deep_nesting.json", '{"format": "quadevo-controller-library", "version": 1, "entries": ' + nest(100000, inner="") + "}", E0)
case(L, "deep_nesting_format.json", '{"format": ' + nest(100000, inner="") + "}", "format")
case(L, "nan.json", library_with(lambda l: None).replace('"tau": 0.05', '"tau": NaN'), "valid JSON")
case(L, "no_entries.json", library_with(lambda l: l.__setitem__("entries", [])), "entries")

# ---- study TOML: quadevo study FILE --out DIR
S = "study"
group = '[[group]]\nname = "g"\npreset = "quick"\n'
case(S, "truncated.toml", 'name = "s"\nseeds = [1, 2', ":2:")
case(S, "no_groups.toml", 'name = "s"\nseeds = [1]\n', "group")
case(S, "unknown_preset.toml", 'seeds = [1]\n[[group]]\nname = "g"\npreset = "paper-lava"\n', "group[0].preset")
case(S, "bad_group_name.toml", 'seeds = [1]\n[[group]]\nname = "a/b"\npreset = "quick"\n', "group[0].name")
case(S, "duplicate_group_name.toml", "seeds = [1]\n" + group + group, "group[1].name")
case(S, "negative_seed.toml", "seeds = [-1]\n" + group, "seeds")
case(S, "seeds_not_array.toml", "seeds = 3\n" + group, "seeds")
case(S, "repeated_seed.toml", "seeds = [4, 4]\n" + group, "seeds")
case(S, "set_unknown_key.toml", "seeds = [1]\n" + group + "[group.set]\nbp.individualz = 3\n", "bp.individualz")
case(S, "set_out_of_range.toml", "seeds = [1]\n" + group + "[group.set]\nbp.individuals = 0\n", "bp.individuals")
case(S, "set_world_not_table.toml", "seeds = [1]\n" + group + "[group.set]\nworld = 3\n", "world")  # was a null dereference
case(S, "set_nan.toml", "seeds = [1]\n" + group + "[group.set]\ncpg.tau = nan\n", "cpg.tau")
case(S, "unknown_top_key.toml", "seeds = [1]\ncolour = 3\n" + group, "colour")
case(S, "preset_and_config.toml", 'seeds = [1]\n[[group]]\nname = "g"\npreset = "quick"\nconfig = "x.toml"\n', "group[0].preset")
case(S, "config_missing.toml", 'seeds = [1]\n[[group]]\nname = "g"\nconfig = "no-such-config.toml"\n', "group[0].config")
case(S, "invalid_utf8.toml", b'name = "s\xff"\nseeds = [1]\n' + group.encode(), ":1:")
case(S, "duplicate_key.toml", "seeds = [1]\nseeds = [2]\n" + group, "seeds")
case(S, "deep_nesting.toml", "seeds = " + nest(100000) + "\n" + group, ":1:")

# ---- checkpoint: copied over checkpoint.json of a finished tiny run, then
# quadevo evolve --resume DIR. The run is tests/data/bad/fixtures/tiny_run.toml
# (2 bacteria, 2 generations).
K = "checkpoint"
g1 = {"format": "quadevo-genome", "version": 1, "joints": [{"neurons": [{"op": "+", "motor": [], "sensory": []}]}]}
res = {"fitness": 100.0, "tilt": 1.0, "remaining": 10.0, "distance": 0.0, "fell": False, "diverged": False,
       "samples": 20, "sim_seconds": 0.2}
valid = {"format": "quadevo-checkpoint", "version": 1, "generation": 2, "total_evaluations": 6,
         "total_simulated": 6, "phenotype_cache_records": 0, "wall_seconds": 1.5, "best_generation": 0,
         "rows": ["0,2,100,100,100,1,1,4,0,1,2,2,0.1", "1,2,100,100,100,1,1,4,0,1,2,2,0.2",
                  "2,2,100,100,100,1,1,4,0,1,2,2,0.3"],
         "population": [{"genome": g1, "result": dict(res)}, {"genome": g1, "result": dict(res)}]}


def ckpt_with(edit):
    c = copy.deepcopy(valid)
    edit(c)
    return json.dumps(c, indent=1)


def set_key(k, v):
    return lambda c: c.__setitem__(k, v)


text = ckpt_with(lambda c: None)
case(K, "truncated.json", text[: len(text) // 2], "valid JSON")
case(K, "not_json.json", "checkpoint\n", "valid JSON")
case(K, "empty.json", "", "valid JSON")
case(K, "wrong_format.json", ckpt_with(set_key("format", "quadevo-genome")), "format")
case(K, "wrong_version.json", ckpt_with(set_key("version", 2)), "version")
case(K, "missing_generation.json", ckpt_with(lambda c: c.pop("generation")), "generation")
case(K, "generation_negative.json", ckpt_with(set_key("generation", -1)), "generation")
case(K, "generation_beyond_run.json", ckpt_with(set_key("generation", 5)), "generation")
case(K, "generation_huge.json", ckpt_with(set_key("generation", 10 ** 20)), "generation")
case(K, "generation_float.json", ckpt_with(set_key("generation", 1.5)), "generation")
case(K, "generation_string.json", ckpt_with(set_key("generation", "2")), "generation")
case(K, "population_short.json", ckpt_with(lambda c: c["population"].pop()), "population")
case(K, "population_genome_impossible.json",
     ckpt_with(lambda c: c["population"][0]["genome"].__setitem__("joints", [])), "population[0].genome")
case(K, "result_fitness_string.json", ckpt_with(lambda c: c["population"][1]["result"].__setitem__("fitness", "low")),
     "population[1].result.fitness")
case(K, "result_missing.json", ckpt_with(lambda c: c["population"][0].pop("result")), "population[0].result")
case(K, "rows_not_array.json", ckpt_with(set_key("rows", "0,2")), "rows")
case(K, "rows_count.json", ckpt_with(lambda c: c["rows"].pop()), "rows")
case(K, "total_evaluations_negative.json", ckpt_with(set_key("total_evaluations", -6)), "total_evaluations")
case(K, "simulated_above_requested.json", ckpt_with(set_key("total_simulated", 60)), "total_simulated")
case(K, "best_generation_later.json", ckpt_with(set_key("best_generation", 3)), "best_generation")
case(K, "cache_records_huge.json", ckpt_with(set_key("phenotype_cache_records", 10 ** 18)), "phenotype_cache_records")
case(K, "wall_seconds_negative.json", ckpt_with(set_key("wall_seconds", -1.0)), "wall_seconds")
case(K, "unknown_key.json", ckpt_with(set_key("colour", "red")), "colour")
case(K, "duplicate_key.json", text.replace('"generation": 2', '"generation": 2, "generation": 1'), "generation")
case(K, "nan.json", text.replace('"wall_seconds": 1.5', '"wall_seconds": NaN'), "valid JSON")
case(K, "deep_nesting.json", ckpt_with(set_key("rows", "ROWS")).replace('"ROWS"', nest(100000, inner="")), "rows")
case(K, "invalid_utf8.json", text.encode().replace(b"quadevo-checkpoint", b"quadevo-check\xffpoint"), "valid JSON")
case(K, "checksum_mismatch.json", ckpt_with(set_key("checksum", "fnv1a64:0000000000000000")), "checksum")
case(K, "checksum_not_string.json", ckpt_with(set_key("checksum", 5)), "checksum")

# ---- terrain and course specs (one spec per file): quadevo simulate GENOME --terrain SPEC --trace OUT
T = "terrain"
for name, spec in [("unknown.txt", "lava"), ("slope_too_steep.txt", "slope:60"), ("slope_nan.txt", "slope:nan"),
                   ("friction_zero.txt", "flat+friction=0"), ("friction_inf.txt", "flat+friction=inf"),
                   ("rough_height_huge.txt", "rough:height=1e300"), ("part_twice.txt", "rough+rough"),
                   ("course_unclosed.txt", "course:flat(3m"), ("course_length_zero.txt", "course:flat(0m)"),
                   ("course_nested.txt", "course:course:flat(3m)(3m)"),
                   ("course_too_many.txt", "course:" + ",".join(["flat(1m)"] * 101)),
                   ("empty.txt", "")]:
    case(T, name, spec, "--terrain")


def main():
    lines = ["# file\texpected substring of the message (beside the file's own name); generated by generate.py"]
    for kind, name, data, field in cases:
        os.makedirs(os.path.join(HERE, kind), exist_ok=True)
        with open(os.path.join(HERE, kind, name), "wb") as f:
            f.write(data)
        lines.append(f"{kind}/{name}\t{field}")
    with open(os.path.join(HERE, "manifest.tsv"), "w") as f:
        f.write("\n".join(lines) + "\n")
    # Controls: the same commands accept these, so a case fails for its defect.
    for name, content in [("valid_checkpoint.json", text), ("good_genome.json", json.dumps(good, indent=1)),
                          ("good_library.json", json.dumps(lib, indent=1))]:
        with open(os.path.join(HERE, "fixtures", name), "w") as f:
            f.write(content + "\n")
    print(len(cases), "cases")


main()
