"""100,000 solves leave the process's memory flat: results, scenes and messages are freed."""
import os

import impcontact


def rss_pages():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1])


def test_100000_solves_leave_memory_flat():
    # the cheapest scene: the nondimensional Hertz problem (closed form), so that the binding's
    # own allocations dominate; a failing solve and a refused key each 1000th time
    for _ in range(2000):
        impcontact.solve(model_alpha0=0.5, model_beta0=0)
    before = rss_pages()
    for i in range(100000):
        r = impcontact.solve(model_alpha0=0.5, model_beta0=0)
        r.lam, r.values(), r.pressure(5)
        if i % 1000 == 0:
            try:
                impcontact.solve(load_P="x")
            except impcontact.InputError:
                pass
    grown = (rss_pages() - before) * os.sysconf("SC_PAGE_SIZE")
    # a leak of one result (some 1 kB) per solve would be 100 MB; allow 4 MB of arena noise
    assert grown < 4 << 20, grown


def test_batches_and_sweeps_leave_memory_flat():
    cases = [{"model.alpha0": 0.5, "model.beta0": 0}] * 2000
    impcontact.batch(cases, jobs=2)
    before = rss_pages()
    for _ in range(10):
        impcontact.batch(cases, jobs=2)
        impcontact.sweep("model.alpha0", [0.5, 0.6, 0.7], model_beta0=0)
    grown = (rss_pages() - before) * os.sysconf("SC_PAGE_SIZE")
    assert grown < 4 << 20, grown
