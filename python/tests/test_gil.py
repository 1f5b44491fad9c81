"""run() releases the GIL while it simulates: other Python threads go on, and two threads
running runs finish sooner than one thread running them one after the other."""

import os
import threading
import time

import pytest

import swarmforage as sf

CONFIG = {"swarm.algorithm": "cpfa"}  # the paper setup: tens of milliseconds a run


def test_other_threads_run_during_a_run():
    window, ticks = {}, []

    def simulate():
        window["start"] = time.perf_counter()
        sf.run(CONFIG, seed=1)
        sf.run(CONFIG, seed=2)
        window["end"] = time.perf_counter()

    thread = threading.Thread(target=simulate)
    thread.start()
    while thread.is_alive():
        ticks.append(time.perf_counter())
    thread.join()
    during = [t for t in ticks if window["start"] < t < window["end"]]
    # Holding the GIL, the simulation would leave this thread a few switch intervals at most.
    assert len(during) > 1000, len(during)


def test_runs_in_two_threads_overlap():
    """Holding the GIL, a run() could not start while the other thread's ran: the intervals
    would be disjoint, whatever the number of cores."""
    intervals = [[], []]

    def simulate(index, seeds):
        for seed in seeds:
            start = time.perf_counter()
            sf.run(CONFIG, seed=seed)
            intervals[index].append((start, time.perf_counter()))

    threads = [threading.Thread(target=simulate, args=(i, seeds))
               for i, seeds in enumerate([[1, 2, 3], [4, 5, 6]])]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    overlap = sum(max(0.0, min(a_end, b_end) - max(a_start, b_start))
                  for a_start, a_end in intervals[0] for b_start, b_end in intervals[1])
    shorter = min(sum(end - start for start, end in runs) for runs in intervals)
    assert overlap > 0.5 * shorter, (overlap, shorter)


def _wall_time(work):
    start = time.perf_counter()
    work()
    return time.perf_counter() - start


def _free_cores():
    return len(os.sched_getaffinity(0)) - os.getloadavg()[0]


@pytest.mark.skipif(len(os.sched_getaffinity(0)) < 2, reason="needs two cores")
def test_two_threads_are_faster_than_one_after_the_other():
    seeds = [[1, 2, 3], [4, 5, 6]]

    def sequential():
        for group in seeds:
            for seed in group:
                sf.run(CONFIG, seed=seed)

    def concurrent():
        threads = [threading.Thread(target=lambda g=g: [sf.run(CONFIG, seed=s) for s in g])
                   for g in seeds]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()

    # Other processes may share the cores: the best of a few tries.
    ratios = []
    for _ in range(4):
        ratios.append(_wall_time(concurrent) / _wall_time(sequential))
        if ratios[-1] < 0.8:
            return
    if _free_cores() < 1.5:  # busy machine: two threads cannot get two cores
        pytest.skip(f"load average {os.getloadavg()[0]:.1f} on {len(os.sched_getaffinity(0))} "
                    f"cores; concurrent/sequential {min(ratios):.2f}")
    assert min(ratios) < 0.8, ratios
