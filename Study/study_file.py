"""Reads a study file (INI written by hand) and expands it into the table of cases.

[study]    name, driver (a driver name such as BladeSpreading, or a path)
[fixed]    options passed to every case (mu-s = 0.3)
[factors]  options with their levels (mu-s = 0.5, 0.4, 0.3); full factorial, first factor slowest
[cases]    optional: list (one case a line: mu-s=0.1 mu-r=0.4; crossed with [factors] if any),
           select (keep the cases matching a line: tool=blade tool-speed=0.01|0.1; lines are or-ed),
           exclude (drop the cases matching a line)
[tools]    optional: tool name = driver (defaults: blade = BladeSpreading, roller = RollerSpreading)
[slurm]    optional: options = extra sbatch options (--partition=short --time=4:00:00)

`tool` (in [fixed] or [factors]) picks the driver and is not passed to it, unless [study] driver
names the driver: then it is that driver's --tool option (MultiLayerSpreading --tool blade|roller).
"""
import ast
import configparser
import itertools
import os
import re

PRESET_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "presets")
DEFAULT_TOOLS = {"blade": "BladeSpreading", "roller": "RollerSpreading"}
SECTIONS = {"study": {"name", "driver"}, "fixed": None, "factors": None,
            "cases": {"list", "select", "exclude"}, "tools": None, "slurm": {"options"}}
RESERVED = {"out", "quiet", "restart", "help", "check", "overwrite"}  # set by the study tool itself
TABLE_COLUMNS = {"index", "case", "status", "driver", "reason", "mass_fraction", "cv", "energy_balance_error",
                 "wall_seconds", "simulated_time", "particles_inserted", "layer_particles"}  # of results.csv
NAME_CHARS = re.compile(r"[^A-Za-z0-9.+-]")
STUDY_NAME = re.compile(r"[A-Za-z0-9+_][A-Za-z0-9.+_-]*")  # one folder name, not '.', '..' or hidden
MAX_STUDY_FILE = 10 ** 6  # bytes


class StudyError(Exception):
    """Bad input (study file, options): exit code 2."""


class Case:
    """One run: its factor values, the driver and the driver's options."""

    def __init__(self, index, name, tool, driver, factors, options):
        self.index, self.name, self.tool, self.driver = index, name, tool, driver
        self.factors = factors    # factor -> level (strings, `tool` included)
        self.options = options    # option -> value (strings) passed to the driver, fixed ones included

    def to_json(self):
        return {"index": self.index, "name": self.name, "tool": self.tool, "driver": self.driver,
                "factors": self.factors, "options": self.options}

    @staticmethod
    def from_json(d):
        return Case(d["index"], d["name"], d["tool"], d["driver"], d["factors"], d["options"])


class Study:
    """The parsed study: name, fixed options, factors, tool -> driver map, the cases."""

    def __init__(self, name, source, fixed, factors, tools, driver, sbatch_options, cases):
        self.name, self.source, self.fixed, self.factors = name, source, fixed, factors
        self.tools, self.driver, self.sbatch_options, self.cases = tools, driver, sbatch_options, cases


def preset_path(name):
    path = os.path.join(PRESET_DIR, name + ".ini")
    if not os.path.isfile(path):
        known = sorted(f[:-4] for f in os.listdir(PRESET_DIR) if f.endswith(".ini"))
        raise StudyError(f"option --preset: unknown preset '{name}'; known: {', '.join(known)}")
    return path


def read_text(path):
    """The study file as text: UTF-8 (a BOM allowed); a binary file, another encoding or an
    unreadable file is a StudyError saying so."""
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_STUDY_FILE + 1)
    except OSError as e:
        raise StudyError(f"study file {path}: {e.strerror or e}")
    if len(data) > MAX_STUDY_FILE:
        raise StudyError(f"study file {path}: larger than {MAX_STUDY_FILE // 1000000} MB: not a study file")
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise StudyError(f"study file {path}: UTF-16 text; save it as UTF-8 (or ASCII)")
    if b"\0" in data:
        raise StudyError(f"study file {path}: a binary file (NUL bytes), not a study file (INI text)")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data[:e.start].count(b"\n") + 1
        raise StudyError(f"study file {path}: not UTF-8 text (byte 0x{data[e.start]:02x} on line {line}); a study "
                         "file is INI text in UTF-8 (or ASCII)")


def shown(line):
    """A bad line of the file, quoted (configparser gives it as its repr up to Python 3.12)."""
    if line[:1] in ("'", '"'):
        try:
            line = ast.literal_eval(line)
        except (ValueError, SyntaxError):
            pass
    return repr(str(line).strip()[:60])


def read_ini(path):
    parser = configparser.ConfigParser(interpolation=None, inline_comment_prefixes=("#", ";"),
                                       empty_lines_in_values=False)
    parser.optionxform = str  # option names keep their case
    text = read_text(path)
    try:
        parser.read_string(text, source=path)
    except configparser.MissingSectionHeaderError as e:
        raise StudyError(f"study file {path}: line {e.lineno}: {e.line.strip()[:60]!r} is outside a section; the "
                         "file starts with a [section] line ([study], [fixed], [factors], ...)")
    except configparser.ParsingError as e:  # every bad line, numbered
        lines = "; ".join(f"line {n}: {shown(line)}" for n, line in e.errors[:3])
        raise StudyError(f"study file {path}: not INI (KEY = VALUE under [section]): {lines}")
    except configparser.Error as e:
        raise StudyError(f"study file {path}: {e.message if hasattr(e, 'message') else e}")
    for section in parser.sections():
        if section not in SECTIONS:
            raise StudyError(f"study file {path}: unknown section [{section}]; allowed: "
                             + ", ".join(f"[{s}]" for s in SECTIONS))
        allowed = SECTIONS[section]
        for key in parser[section]:
            if allowed is not None and key not in allowed:
                raise StudyError(f"study file {path}: [{section}] {key}: unknown key; allowed: "
                                 + ", ".join(sorted(allowed)))
    return parser


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return None


def same_level(a, b):
    """Levels compare as numbers when both are numbers (0.10 == 0.1), else as strings."""
    x, y = as_number(a), as_number(b)
    return x == y if x is not None and y is not None else a == b


def parse_levels(path, factor, text):
    levels = [v.strip() for v in text.split(",")]
    if not levels or any(v == "" for v in levels):
        raise StudyError(f"study file {path}: [factors] {factor}: empty level in '{text}'")
    for i, a in enumerate(levels):
        for b in levels[:i]:
            if same_level(a, b):
                raise StudyError(f"study file {path}: [factors] {factor}: level {a} given twice")
    return levels


def parse_assignments(where, line):
    """'mu-s=0.1 tool=blade|roller' -> {'mu-s': ['0.1'], 'tool': ['blade', 'roller']}"""
    out = {}
    for item in line.split():
        key, sep, value = item.partition("=")
        if not sep or not key or not value:
            raise StudyError(f"{where}: '{item}' is not factor=value (several values: a|b)")
        out[key] = value.split("|")
    return out


def lines_of(text):
    return [line.strip() for line in text.splitlines() if line.strip()]


def folder_name(factors):
    """blade_mu-s0.5_mu-r0.1_bond-number4_tool-speed0.01: the tool bare, other factors as name+level."""
    parts = [value if key == "tool" else key + value for key, value in factors.items()]
    return "_".join(NAME_CHARS.sub("-", part) for part in parts) if parts else "case"


def matches(conditions, factors):
    return all(key in factors and any(same_level(factors[key], v) for v in values)
               for key, values in conditions.items())


def check_conditions(where, conditions, factors):
    for key, values in conditions.items():
        if key not in factors:
            raise StudyError(f"{where}: '{key}' is not a factor; factors: {', '.join(factors)}")
        for v in values:
            if not any(same_level(v, level) for level in factors[key]):
                raise StudyError(f"{where}: {key}={v} is not a level of {key}; levels: "
                                 + ", ".join(factors[key]))


def combinations(path, parser, factors):
    """The factor settings of every case before select/exclude: the list, or the full factorial."""
    names = list(factors)
    factorial = [dict(zip(names, values)) for values in itertools.product(*factors.values())]
    listed = parser.get("cases", "list", fallback=None)
    if listed is None:
        return factorial
    out = []
    for n, line in enumerate(lines_of(listed)):
        settings = parse_assignments(f"study file {path}: [cases] list line {n + 1}", line)
        if any(len(v) != 1 for v in settings.values()):
            raise StudyError(f"study file {path}: [cases] list line {n + 1}: one value per factor")
        for key in settings:
            if key in factors:
                raise StudyError(f"study file {path}: [cases] list line {n + 1}: {key} is also in [factors]")
        out.append({k: v[0] for k, v in settings.items()})
    if not out:
        raise StudyError(f"study file {path}: [cases] list is empty")
    listed_factors = {}
    for case in out:
        for key, value in case.items():
            levels = listed_factors.setdefault(key, [])
            if not any(same_level(value, level) for level in levels):
                levels.append(value)
    crossed = dict(factors)
    factors.clear()  # the listed factors first, then those of [factors]
    factors.update(listed_factors)
    factors.update(crossed)
    return [dict(case, **setting) for case in out for setting in factorial]


def load(path, overrides=(), selects=()):
    """Parses and expands a study file; overrides are KEY=VALUE fixed options, selects extra filters."""
    parser = read_ini(path)
    name = parser.get("study", "name", fallback=None)
    if name is None:  # the file's name, made a folder name
        name = re.sub(r"[^A-Za-z0-9.+_-]", "-", os.path.splitext(os.path.basename(path))[0]).lstrip(".-") or "study"
    elif not STUDY_NAME.fullmatch(name) or len(name) > 100:
        raise StudyError(f"study file {path}: [study] name = {name!r}: not allowed; the name is a folder in the "
                         "output folder (out/study/NAME): letters, digits and . + _ - only, starting with a letter, "
                         "a digit, + or _ (at most 100 characters)")
    fixed = dict(parser["fixed"]) if parser.has_section("fixed") else {}
    factors = {k: parse_levels(path, k, v) for k, v in parser["factors"].items()} \
        if parser.has_section("factors") else {}
    for text in overrides:
        key, sep, value = text.partition("=")
        key, value = key.strip(), value.strip()
        if not sep or not key:
            raise StudyError(f"option --set: '{text}' is not KEY=VALUE")
        if key in factors:
            raise StudyError(f"option --set: {key} is a factor; use --select {key}=VALUE to pick levels")
        fixed[key] = value
    tools = dict(DEFAULT_TOOLS)
    if parser.has_section("tools"):
        tools.update(parser["tools"])
    settings = combinations(path, parser, factors)
    for key in list(fixed) + list(factors):
        if key in RESERVED:
            raise StudyError(f"study file {path}: option '{key}' is set by the study tool; remove it")
        if key in fixed and key in factors:
            raise StudyError(f"study file {path}: '{key}' is both fixed and a factor")
        if key in factors and key in TABLE_COLUMNS:
            raise StudyError(f"study file {path}: factor '{key}' has the name of a column of the results table")
    driver = parser.get("study", "driver", fallback=None)
    uses_tool = "tool" in fixed or "tool" in factors
    if not driver and not uses_tool:
        raise StudyError(f"study file {path}: no driver: set [study] driver = NAME or a tool factor")
    filters = []
    for key, where in (("select", "[cases] select"), ("exclude", "[cases] exclude")):
        lines = [parse_assignments(f"study file {path}: {where}", line)
                 for line in lines_of(parser.get("cases", key, fallback=""))]
        filters.append(lines)
    cli = [parse_assignments("option --select", line) for line in selects]
    for conditions in filters[0] + filters[1]:
        check_conditions(f"study file {path}: [cases]", conditions, factors)
    for conditions in cli:
        check_conditions("option --select", conditions, factors)
    keep = [s for s in settings
            if (not filters[0] or any(matches(c, s) for c in filters[0]))
            and (not cli or any(matches(c, s) for c in cli))
            and not any(matches(c, s) for c in filters[1])]
    if not keep:
        raise StudyError(f"study file {path}: no case left after select/exclude")

    cases, names = [], {}
    for setting in keep:
        tool = setting.get("tool", fixed.get("tool"))
        tool_picks_driver = tool is not None and not driver
        if tool_picks_driver and tool not in tools:
            raise StudyError(f"study file {path}: tool '{tool}' has no driver; known tools: {', '.join(tools)} "
                             "(add it to [tools])")
        options = {k: v for k, v in {**fixed, **setting}.items() if k != "tool" or not tool_picks_driver}
        case = Case(len(cases), folder_name(setting), tool, tools[tool] if tool_picks_driver else driver, setting,
                    options)
        if case.name.startswith("."):  # '..' (a tool named so) would escape the cases folder
            raise StudyError(f"study file {path}: case {case.index} gets the folder name {case.name!r}; a folder "
                             "name may not start with '.' (rename the tool or the level)")
        if case.name in names:
            raise StudyError(f"study file {path}: cases {names[case.name]} and {case.index} both get the folder "
                             f"name {case.name}")
        names[case.name] = case.index
        cases.append(case)
    sbatch = parser.get("slurm", "options", fallback="").split()
    return Study(name, os.path.abspath(path), fixed, factors, tools, driver, sbatch, cases)
