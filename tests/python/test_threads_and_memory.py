"""Runs in parallel threads are the runs in sequence; many runs keep memory flat."""

from __future__ import annotations

import threading

import vtolsim
from conftest import SCENES, report_scenes


def test_two_threads_fly_one_scene_as_a_sequence_flies_it(run11):
    in_sequence = vtolsim.run(run11).summary
    in_threads: list = [None, None]

    def fly(i: int) -> None:
        in_threads[i] = vtolsim.run(run11).summary

    threads = [threading.Thread(target=fly, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert in_threads == [in_sequence, in_sequence]


def test_python_goes_on_while_a_run_flies():
    # The landing flies about 0.3 s. With the GIL released the main thread counts on while it
    # flies; held, the main thread would not even return from wait() before the run ended.
    landing = vtolsim.load_scene(SCENES / "landing.toml")
    about_to_fly, flown = threading.Event(), []

    def fly() -> None:
        about_to_fly.set()
        flown.append(vtolsim.run(landing))

    flying = threading.Thread(target=fly)
    flying.start()
    about_to_fly.wait()
    count = 0
    while flying.is_alive():
        count += 1
    flying.join()
    assert flown[0].status == "landed"
    assert count > 1000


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
    # 9,000 runs of ~33 KiB each (log, summary): a leak of even 1 % of a run would add 3 MiB
    # (holding on to the results grows it by about 300 MB).
    assert grown < 2048, f"RSS grew {grown} KiB over 9,000 runs"


def test_laws_simulations_and_batches_keep_the_resident_memory_flat(run11):
    scene = run11.replace(sim={"max_time_s": 0.2})

    def fly(n: int) -> None:
        for _ in range(n):
            vtolsim.run(scene, guidance=lambda state: (state["vxc_mps"], state["vzc_mps"])).log
            sim = vtolsim.Simulation(scene)
            for _ in range(20):
                sim.step(sim.state["vxc_mps"], sim.state["vzc_mps"])
        for _ in range(n // 100):
            for result in vtolsim.run_many([scene] * 100, jobs=2):
                result.log

    fly(300)
    before = rss_kib()
    fly(2000)
    grown = rss_kib() - before
    assert grown < 2048, f"RSS grew {grown} KiB over 2,000 of each"
