#!/usr/bin/env python3
"""The command line against mutated inputs (issue 17): scenes for `run`, logs for `plot` and
`render`. Whatever the mutation, vtolsim must not die by a signal, hang, exit 0 with a
non-finite number in any output, or exit 2 (bad input) and leave a file behind.

    mutation_test.py VTOLSIM [SCENE_CASES] [LOG_CASES] [SEED]

Deterministic for a seed; a failing case's input is kept in $TMPDIR/vtolsim-mutation-failures/.
"""

from __future__ import annotations

import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TIMEOUT_S = 120
EXTREMES = ["nan", "inf", "-inf", "1e308", "-1e308", "1e-320", "0", "-0.0", "1e18", "-1e18",
            "99999999999999999999", "0x7fffffff", "true", '""', "[]", "{}", '"x"']
NUMBER = re.compile(r"(?<![\w.])-?\d+(\.\d+)?([eE][-+]?\d+)?(?![\w.])")


def mutate(text: str, rng: random.Random) -> str:
    """One to three edits of a kind a fuzzer or a careless hand makes."""
    for _ in range(rng.randint(1, 3)):
        kind = rng.randrange(7)
        lines = text.splitlines(keepends=True) or [""]
        if kind == 0:  # a number replaced by an extreme
            numbers = list(NUMBER.finditer(text))
            if numbers:
                m = rng.choice(numbers)
                text = text[: m.start()] + rng.choice(EXTREMES) + text[m.end():]
        elif kind == 1:  # a character deleted
            if text:
                i = rng.randrange(len(text))
                text = text[:i] + text[i + 1:]
        elif kind == 2:  # a byte inserted
            i = rng.randrange(len(text) + 1)
            text = text[:i] + rng.choice('[]{}="\'.,#\n\t\\x\x00é') + text[i:]
        elif kind == 3:  # a line duplicated
            i = rng.randrange(len(lines))
            lines.insert(i, lines[i])
            text = "".join(lines)
        elif kind == 4:  # a line deleted
            del lines[rng.randrange(len(lines))]
            text = "".join(lines)
        elif kind == 5:  # truncated
            text = text[: rng.randrange(len(text) + 1)]
        else:  # two lines swapped
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
            text = "".join(lines)
    return text


# The keys whose null is a value of its own (no terminal state, no touchdown, no expected
# Table 4 row, no off-trim attitude on the ground, no file for a synthesized schedule): any
# other null in vtolsim's JSON is a number that was not finite, which its JSON library
# writes as null.
NULLABLE_KEYS = {"terminal", "touchdown", "report", "theta_off_trim_max_deg", "file"}


def null_in(value, where: str = "") -> str | None:
    """The first null under a key not in NULLABLE_KEYS, as its path."""
    if isinstance(value, dict):
        for key, item in value.items():
            if item is None and key not in NULLABLE_KEYS:
                return f"{where}.{key}"
            found = null_in(item, f"{where}.{key}")
            if found:
                return found
    elif isinstance(value, list):
        for i, item in enumerate(value):
            found = "{}[{}]".format(where, i) if item is None else null_in(item, f"{where}[{i}]")
            if found:
                return found
    return None


def non_finite_in(directory: Path) -> str | None:
    """The first output holding a non-finite number: NaN/Infinity or a null that stands for
    one in JSON, nan/inf in CSV."""
    for path in sorted(directory.rglob("*")):
        if path.suffix == ".json":
            bad = []
            value = json.loads(path.read_text(), parse_constant=bad.append)
            if bad:
                return f"{path.name}: {bad[0]}"
            if not path.name.startswith(".vtolsim-manifest"):
                where = null_in(value)
                if where:
                    return f"{path.name}: null at {where}"
        elif path.suffix == ".csv":
            for n, line in enumerate(path.read_text().splitlines(), 1):
                for field in line.split(","):
                    try:
                        if not math.isfinite(float(field)):
                            return f"{path.name}:{n}: {field}"
                    except ValueError:
                        pass
    return None


def files_under(directory: Path) -> set[str]:
    return {str(p.relative_to(directory)) for p in directory.rglob("*")}


class Failures:
    def __init__(self) -> None:
        self.kept = Path(tempfile.gettempdir()) / "vtolsim-mutation-failures"
        self.count = 0

    def add(self, case: str, why: str, inputs: list[Path], output: str) -> None:
        self.count += 1
        keep = self.kept / case
        keep.mkdir(parents=True, exist_ok=True)
        for p in inputs:
            shutil.copy(p, keep / p.name)
        print(f"FAIL {case}: {why} (input kept in {keep})\n  {output.strip()[-600:]}")


def run(command: list[str], cwd: Path) -> tuple[int | None, str]:
    try:
        done = subprocess.run(command, cwd=cwd, capture_output=True, text=True, errors="replace",
                              timeout=TIMEOUT_S, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return None, f"no answer in {TIMEOUT_S} s"
    return done.returncode, done.stdout + done.stderr


def judge(case: str, code: int | None, output: str, out: Path, before: set[str], work: Path,
          inputs: list[Path], failures: Failures, counts: dict) -> None:
    counts[code] = counts.get(code, 0) + 1
    if code is None:
        failures.add(case, "hung", inputs, output)
    elif code < 0 or code >= 128:
        failures.add(case, f"died by signal {-code if code < 0 else code - 128}", inputs, output)
    elif code == 0 and out.exists() and (bad := non_finite_in(out)):
        failures.add(case, f"exit 0 with a non-finite number: {bad}", inputs, output)
    elif code == 2 and files_under(work) != before:
        left = sorted(files_under(work) - before)
        failures.add(case, f"exit 2 left files behind: {left[:5]}", inputs, output)


def main() -> int:
    vtolsim = sys.argv[1]
    scene_cases = int(sys.argv[2]) if len(sys.argv) > 2 else 300
    log_cases = int(sys.argv[3]) if len(sys.argv) > 3 else 60
    rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 17)
    failures, counts = Failures(), {}
    scenes = sorted((ROOT / "scenes").glob("*.toml"))
    with tempfile.TemporaryDirectory(prefix="vtolsim-mutation-") as tmp:
        tmp_path = Path(tmp)
        for i in range(scene_cases):
            work = tmp_path / f"scene-{i}"
            work.mkdir()
            source = rng.choice(scenes)
            scene = work / source.name
            # Shorter flights keep the cases quick: the start-flare scenes stop 400 m on.
            text = source.read_text().replace("[sim]", "[sim]\nstop_x_m = -3100", 1)
            if "[sim]" not in text:
                text += "\n[sim]\nstop_x_m = -3100\n"
            scene.write_text(mutate(text, rng), errors="surrogateescape")
            before = files_under(work)
            code, output = run([vtolsim, "run", str(scene), "--no-plots", "--out", str(work / "out")],
                               work)
            judge(f"scene-{i}-{source.stem}", code, output, work / "out", before, work, [scene],
                  failures, counts)
            shutil.rmtree(work)
        # A short run's directory, its log mutated, for plot and render.
        base = tmp_path / "base-run"
        code, output = run([vtolsim, "run", str(ROOT / "scenes" / "run11-high50.toml"), "--no-plots",
                            "--set", "sim.stop_x_m=-3400", "--log-every", "10", "--out", str(base)],
                           tmp_path)
        if code != 0:
            print(f"FAIL: the base run for the log cases did not fly ({code}): {output}")
            return 1
        log_text = (base / "log.csv").read_text()
        for i in range(log_cases):
            work = tmp_path / f"log-{i}"
            shutil.copytree(base, work / "run")
            (work / "run" / "log.csv").write_text(mutate(log_text, rng))
            before = files_under(work)
            if i % 3 == 2:
                command = [vtolsim, "render", str(work / "run"), "--video", str(work / "v.mp4"),
                           "--width", "96", "--height", "64", "--fps", "2"]
                out = work / "v.mp4"
            else:
                command = [vtolsim, "plot", str(work / "run"), "--out", str(work / "plots")]
                out = work / "plots"
            code, output = run(command, work)
            judge(f"log-{i}-{command[1]}", code, output, out, before, work,
                  [work / "run" / "log.csv"], failures, counts)
            shutil.rmtree(work)
    by_code = ", ".join(f"exit {c}: {n}" for c, n in sorted(counts.items(), key=lambda kv: str(kv[0])))
    print(f"{scene_cases} mutated scenes and {log_cases} mutated logs: {by_code}")
    print(f"{scene_cases + log_cases - failures.count} passed, {failures.count} failed")
    return 1 if failures.count else 0


if __name__ == "__main__":
    sys.exit(main())
