#!/usr/bin/python3
"""Validates rigd's shipped YAML against the generated JSON Schemas in config/.

  check_schema.py SOURCE_DIR             every shipped file validates (rig, scenario, plant)
  check_schema.py SOURCE_DIR --negative  a misspelt key and an out-of-range number are refused

Files are parsed as YAML 1.2, as yaml-cpp and VS Code's YAML extension do: PyYAML alone (1.1)
would read `1e-3` as a string and `on` as a boolean.
"""
import copy
import json
import pathlib
import re
import sys

import jsonschema
import yaml


class Yaml12Loader(yaml.SafeLoader):
    pass


# YAML 1.2 core schema floats (1e-3, .5, -.inf) and booleans (true/false only).
Yaml12Loader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag not in ("tag:yaml.org,2002:float", "tag:yaml.org,2002:bool")]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$|^[-+]?\.(inf|Inf|INF)$|^\.(nan|NaN|NAN)$"),
    list("-+0123456789."),
)
Yaml12Loader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(true|True|TRUE|false|False|FALSE)$"),
                                   list("tTfF"))
# An integer-looking value resolved as float above is still an int.
Yaml12Loader.add_implicit_resolver("tag:yaml.org,2002:int", re.compile(r"^[-+]?[0-9]+$"), list("-+0123456789"))
for k in list(Yaml12Loader.yaml_implicit_resolvers):
    # ints first so "10" stays an int
    Yaml12Loader.yaml_implicit_resolvers[k].sort(key=lambda e: e[0] != "tag:yaml.org,2002:int")

REGENERATE = "build/tools/rigd-schema --write config  (then commit config/*.schema.json)"


def load(path):
    with open(path) as f:
        return yaml.load(f, Loader=Yaml12Loader)


def validators(src):
    out = {}
    for kind, name in (("rig", "rigd.schema.json"), ("scenario", "rigd-scenario.schema.json"),
                       ("plant", "rigd-plant.schema.json")):
        schema = json.loads((src / "config" / name).read_text())
        jsonschema.Draft7Validator.check_schema(schema)
        out[kind] = jsonschema.Draft7Validator(schema)
    return out


def shipped(src):
    for sub in ("config", "config/hardware", "config/scenarios", "tests/vm", "config/rigs"):
        for p in sorted((src / sub).glob("*.yaml")):
            yield p


def kind_of(path, doc):
    if path.parent.name == "rigs":
        return "plant"  # included by rig files as hal.sim.channels[i].plant
    return "scenario" if isinstance(doc, dict) and "variants" in doc else "rig"


def errors(validator, doc):
    return ["/".join(map(str, e.absolute_path)) + ": " + e.message for e in validator.iter_errors(doc)]


def check_all(src, v):
    failed = 0
    for p in shipped(src):
        doc = load(p)
        kind = kind_of(p, doc)
        errs = errors(v[kind], doc)
        print(("FAIL " if errs else "ok   ") + kind.ljust(8) + str(p.relative_to(src)))
        for e in errs[:20]:
            print("       " + e)
        failed += bool(errs)
    if failed:
        print(f"{failed} shipped file(s) do not validate. If the Reader now declares new keys, "
              f"regenerate the schemas: {REGENERATE}")
    return 1 if failed else 0


def misspell_first_key(section):
    """Renames the section's first key other than `type` to key + "x"; returns the key."""
    key = next(k for k in section if k != "type")
    section[key + "x"] = section.pop(key)
    return key


def set_valve_limit(rig):
    rig["channels"][0]["valve_limit_V"] = 25.0  # the Reader's range is (0, 10] V
    return "channels[0].valve_limit_V = 25 (range (0, 10])"


def set_unknown_controller(rig):
    rig["channels"][0]["controller"]["type"] = "no_such_controller"
    return "an unknown controller type"


def misspell_controller_key(rig):
    key = misspell_first_key(rig["channels"][0]["controller"])
    return f"channels[0].controller.{key}x (misspelt {key})"


def misspell_reference_key(rig):
    # The reference's branches are written once under "definitions" and reached by "$ref": a
    # validator that ignored the reference would accept this.
    key = misspell_first_key(rig["channels"][0]["reference"])
    return f"channels[0].reference.{key}x (misspelt {key}, behind a $ref)"


BREAKAGES = [misspell_controller_key, set_valve_limit, set_unknown_controller,
             misspell_reference_key]


def check_negative(src, v):
    base = load(src / "config" / "sim.yaml")
    assert not errors(v["rig"], base), "config/sim.yaml must validate before it is broken"
    status = 0
    for breakage in BREAKAGES:
        broken = copy.deepcopy(base)
        what = breakage(broken)
        if not errors(v["rig"], broken):
            print(f"FAIL: {what} was accepted")
            status = 1
    if status == 0:
        print("ok: misspelt keys (inline and behind a $ref), out-of-range number and unknown "
              "controller type are all refused")
    return status


def main():
    src = pathlib.Path(sys.argv[1])
    v = validators(src)
    return check_negative(src, v) if "--negative" in sys.argv[2:] else check_all(src, v)


if __name__ == "__main__":
    sys.exit(main())
