"""voxface: voice-driven facial animation (Brand & Shan, MERL TR-98-20).

    import voxface
    model = voxface.Model.load()             # the embedded default model, or load("x.vxf")
    motion = model.animate("speech.wav")     # or model.animate(samples, 16000)
    motion.points.shape                      # (frames, points, 2)
    motion.save("speech.json")

The compiled parts are _voxface (libvoxface: no OpenCV) and _voxface_track (libvoxface_train),
which track() imports on first use. docs/python.md has the whole API.
"""
from ._voxface import (  # noqa: F401
    Error,
    Model,
    Motion,
    __version__,
    exporter_names,
    features,
    set_log_level,
)


def track(video, tracker="dlib", threads=1):
    """Facial points in a video, as `voxface track VIDEO` computes them.

    Returns a dict: names (P), fps, times (T), points (T x P x 2, image pixels), registered
    (T x P x 2, head motion removed), confidence (T x P), edges. Loads libvoxface_train (OpenCV,
    dlib) the first time; that also adds the mp4 exporter to Motion.save.
    """
    from ._voxface_track import track as _track

    return _track(video, tracker, threads)


__all__ = ["Error", "Model", "Motion", "exporter_names", "features", "set_log_level", "track"]
