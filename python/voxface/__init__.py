"""voxface: voice-driven facial animation (Brand & Shan, MERL TR-98-20).

    import voxface
    model = voxface.Model.load()             # the embedded default model, or load("x.vxf")
    motion = model.animate("speech.wav")     # or model.animate(samples, 16000)
    motion.points.shape                      # (frames, points, 2)
    motion.save("speech.json")

The compiled parts are _voxface (libvoxface: no OpenCV) and _voxface_track (libvoxface_train),
which track() imports on first use. docs/python.md has the whole API.
"""
import os as _os
import sys as _sys

# libvoxface's symbols into the global scope, so libvoxface_train (loaded by track()) binds to
# the same log state (src/core/log.h) and set_log_level reaches the tracker's messages too.
_flags = _sys.getdlopenflags()
_sys.setdlopenflags(_flags | _os.RTLD_GLOBAL)
try:
    from . import _voxface  # noqa: F401
finally:
    _sys.setdlopenflags(_flags)

from ._voxface import (  # noqa: E402,F401
    Error,
    Model,
    Motion,
    __version__,
    exporter_names,
    features,
    set_log_level,
)


def track(video, tracker="dlib", threads=1, **options):
    """Facial points in a video, as `voxface track VIDEO` computes them.

    Keywords are the tracking options of docs/options.md by key (tracker, threads, track_smooth,
    track_passes, landmark_model, ...). Returns a dict: names (P), fps, times (T), points
    (T x P x 2, image pixels), registered (T x P x 2, head motion removed), confidence (T x P),
    edges. Loads libvoxface_train (OpenCV, dlib) the first time; that also adds the mp4 exporter
    to Motion.save.
    """
    from ._voxface_track import track as _track

    return _track(video, dict(options, tracker=tracker, threads=threads))


__all__ = ["Error", "Model", "Motion", "exporter_names", "features", "set_log_level", "track"]
