"""voxface: voice-driven facial animation (Brand & Shan, MERL TR-98-20).

    import voxface
    model = voxface.Model.load()             # the embedded default model, or load("x.vxf")
    motion = model.animate("speech.wav")     # or model.animate(samples, 16000)
    motion.points.shape                      # (frames, points, 2)
    motion.save("speech.json")

The compiled parts are _voxface (libvoxface: no OpenCV) and _voxface_track (libvoxface_train),
which track() imports on first use. docs/python.md has the whole API.
"""
# _voxface_track's libvoxface_train links libvoxface and calls into it, so both modules share one
# log level and sink (set_log_level reaches the tracker's messages) with no RTLD_GLOBAL.
from ._voxface import (  # noqa: F401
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
