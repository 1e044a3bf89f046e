"""What this machine can hold: a memory estimate of a job's frames, checked before it starts.

The software rasteriser's peak working set for one frame was measured at 50-66 bytes per
pixel (``resource.getrusage`` around one ``render.render`` of the default world at
400x300 and 1600x1200); :data:`RENDER_BYTES_PER_PIXEL` adds a margin. A job that would
need more than the memory the machine has available is refused with one line (ValueError)
before anything is rendered or written, instead of a ``MemoryError`` traceback minutes in.
"""
from __future__ import annotations

import math
import os

__all__ = ["RENDER_BYTES_PER_PIXEL", "available_memory_bytes", "check_frames_fit", "format_bytes"]

#: bytes per pixel of one frame being rendered (measured 50-66, see the module doc)
RENDER_BYTES_PER_PIXEL = 100
#: bytes per pixel of a kept RGB frame (uint8)
RGB_BYTES_PER_PIXEL = 3


def available_memory_bytes() -> int:
    """The memory available to a new job: ``MemAvailable`` of ``/proc/meminfo`` (Linux),
    else the physical memory."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return 1 << 62                   # unknown: no limit from this check


def format_bytes(n: float) -> str:
    """``n`` bytes as text in binary units (``"71.1 PiB"``)."""
    for unit in ("B", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if abs(n) < 1024 or unit == "PiB":
            return f"{n:.1f} {unit}" if unit != "B" else f"{int(n)} B"
        n /= 1024
    return f"{n:.1f} PiB"


def check_frames_fit(width: int, height: int, *, kept_frames: int = 0, processes: int = 1,
                     what: str = "--width x --height") -> int:
    """The estimated bytes of rendering ``width`` x ``height`` frames in ``processes``
    processes at once, keeping ``kept_frames`` RGB frames; ValueError naming the size, the
    estimate and the machine's available memory when it does not fit."""
    for name, v in (("width", width), ("height", height)):
        if isinstance(v, bool) or not isinstance(v, int) or v < 1:
            raise ValueError(f"image {name} must be a whole number of pixels >= 1, got {v!r}")
    pixels = width * height
    need = pixels * (RENDER_BYTES_PER_PIXEL * max(1, processes) + RGB_BYTES_PER_PIXEL * max(0, kept_frames))
    have = available_memory_bytes()
    if need > have:
        kept = f", {kept_frames:,} frames kept" if kept_frames else ""
        procs = f" in {processes} processes" if processes > 1 else ""
        render_need = pixels * RENDER_BYTES_PER_PIXEL * max(1, processes)
        if kept_frames and render_need < have:
            allowed = f"at most {(have - render_need) // (pixels * RGB_BYTES_PER_PIXEL):,} frames of that size"
        else:
            biggest = have // (RENDER_BYTES_PER_PIXEL * max(1, processes) + RGB_BYTES_PER_PIXEL * max(0, kept_frames))
            w43 = math.isqrt(biggest * 4 // 3)
            allowed = f"about {biggest:,} pixels a frame, e.g. {w43}x{w43 * 3 // 4}"
        raise ValueError(f"{what} {width}x{height}{kept}{procs} needs about {format_bytes(need)} of memory; this "
                         f"machine has {format_bytes(have)} available (allowed: {allowed})")
    return need


#: bytes a frame's record takes in memory while a dataset is written (its pose, box and
#: conditions in Python objects and in meta.json; a generous bound)
RECORD_BYTES_PER_FRAME = 4096
#: the least a PNG frame takes on disk per pixel (smooth renders compress to about 1 byte a
#: pixel; noisy ones take more): a lower bound, so only a clearly impossible set is refused
PNG_BYTES_PER_PIXEL = 1.0


def check_dataset_fits(folder, n_frames: int, width: int, height: int, what: str = "the dataset") -> None:
    """ValueError when ``n_frames`` frames of ``width`` x ``height`` cannot fit: their records
    in memory, their PNGs (at least :data:`PNG_BYTES_PER_PIXEL` a pixel) on the disk of
    ``folder`` (its nearest existing parent)."""
    import shutil
    from pathlib import Path
    need_mem = n_frames * RECORD_BYTES_PER_FRAME
    have_mem = available_memory_bytes()
    if need_mem > have_mem:
        raise ValueError(f"{what} has {n_frames:,} frames, whose records need about {format_bytes(need_mem)} of "
                         f"memory; this machine has {format_bytes(have_mem)} available (allowed: at most "
                         f"{have_mem // RECORD_BYTES_PER_FRAME:,} frames)")
    where = Path(folder).absolute()
    while not where.exists() and where.parent != where:
        where = where.parent
    try:
        free = shutil.disk_usage(where).free
    except OSError:
        return
    need_disk = n_frames * width * height * PNG_BYTES_PER_PIXEL
    if need_disk > free:
        raise ValueError(f"{what} has {n_frames:,} frames of {width}x{height}, at least {format_bytes(need_disk)} on "
                         f"disk; {str(where)!r} has {format_bytes(free)} free (allowed: at most "
                         f"{int(free // (width * height * PNG_BYTES_PER_PIXEL)):,} frames of that size)")
