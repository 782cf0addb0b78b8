"""Runs in parallel threads are the runs in sequence; many runs keep memory flat."""

from __future__ import annotations

import threading

import vtolsim
from conftest import report_scenes


def test_two_threads_fly_what_a_sequence_flies():
    scenes = [vtolsim.load_scene(p) for p in report_scenes()[:2]]
    in_sequence = [vtolsim.run(s).summary for s in scenes]
    in_threads: list = [None, None]

    def fly(i: int) -> None:
        in_threads[i] = vtolsim.run(scenes[i]).summary

    threads = [threading.Thread(target=fly, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert in_threads == in_sequence


def test_run_many_gives_each_scene_its_own_result_whatever_the_jobs():
    scenes = [vtolsim.load_scene(p) for p in report_scenes()]
    one = [r.summary for r in vtolsim.run_many(scenes, jobs=1)]
    two = [r.summary for r in vtolsim.run_many(scenes, jobs=2)]
    assert one == two == [vtolsim.run(s).summary for s in scenes]
    assert [r["scene"] for r in one] == [s.name for s in scenes]


def rss_kib() -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS in /proc/self/status")


def test_ten_thousand_runs_keep_the_resident_memory_flat(run11):
    # A short flight (0.2 s of it), loaded, flown and read back each time: what Python holds
    # of a run is all freed with it.
    scene = run11.replace(sim={"max_time_s": 0.2})

    def fly(n: int) -> None:
        for _ in range(n):
            result = vtolsim.run(scene)
            assert result.status == "timeout"
            assert len(result.log["x_m"]) == 21 and result.summary["steps"] == 20

    fly(1000)  # the allocator's pools and Python's caches warmed up
    before = rss_kib()
    fly(9000)
    grown = rss_kib() - before
    # 9,000 runs of ~25 KiB each (log, summary): a leak of even 1 % of a run would add 2 MiB.
    assert grown < 2048, f"RSS grew {grown} KiB over 9,000 runs"
