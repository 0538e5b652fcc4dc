"""Pictures and movies of simulated runs: gait videos and their snapshot strips (the paper's
Figs. 11-12), and the 3D animation of a reconfiguration trace (docs/gaits.md, docs/reconfig.md).
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.viz.reconfig_animation import animate, check_animation
    from roombots.viz.video import GaitVideo, VideoOptions, record_gait, strip, write_gait_video, write_mp4, write_png

__all__ = [
    "GaitVideo",
    "VideoOptions",
    "animate",
    "check_animation",
    "record_gait",
    "strip",
    "write_gait_video",
    "write_mp4",
    "write_png",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "reconfig_animation": ("animate", "check_animation"),
    "video": ("GaitVideo", "VideoOptions", "record_gait", "strip", "write_gait_video", "write_mp4", "write_png"),
})
