"""animate, features and track release the GIL: threads run concurrently and agree."""
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import voxface
from conftest import read_wav


def test_two_threads_animate_concurrently(model, speech_wav, speech_motion):
    pcm, rate = read_wav(speech_wav)
    with ThreadPoolExecutor(2) as pool:
        jobs = [pool.submit(model.animate, str(speech_wav)), pool.submit(model.animate, pcm, rate),
                pool.submit(model.animate, str(speech_wav), soft=True)]
        a, b, soft = (j.result() for j in jobs)
    assert np.array_equal(a.points, speech_motion.points)
    assert np.array_equal(b.points, speech_motion.points)
    assert np.array_equal(soft.points, model.animate(str(speech_wav), soft=True).points)


def test_python_runs_while_animate_works(model, speech_wav):
    # A minute of speech (the sentence looped) takes long enough that, with the GIL held, the
    # main thread's loop below would barely advance; released, it spins freely.
    pcm, rate = read_wav(speech_wav)
    long = np.tile(pcm[:, 0], 15)
    done = threading.Event()
    result = {}

    def work():
        result["motion"] = model.animate(long, rate)
        done.set()

    worker = threading.Thread(target=work)
    spins = 0
    start = time.perf_counter()
    worker.start()
    while not done.is_set():
        spins += 1
    worker.join()
    elapsed = time.perf_counter() - start
    assert result["motion"].frames > 1000
    assert elapsed > 0.05, "too short to tell"
    assert spins > 10000, f"{spins} loop turns in {elapsed:.2f} s: the GIL was held"


def test_features_in_threads(speech_wav):
    with ThreadPoolExecutor(2) as pool:
        (n1, v1), (n2, v2) = pool.map(voxface.features, [speech_wav, speech_wav])
    assert n1 == n2 and np.array_equal(v1, v2)
