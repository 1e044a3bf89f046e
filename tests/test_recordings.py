"""Recordings (matfly_core.loop.recordings): each format read back with its own reader and
compared with the flight's log.npz and with the camera model of the same flight.

- ROS 2 bag: rosbags' reader (messages deserialised with its typestore) and, for the MCAP
  container on its own, the ``mcap`` package's reader; metadata.yaml with PyYAML.
- Rerun: rerun's own reader (``rerun.chunk.RrdReader``: the file's chunks as Arrow batches).
- The references are log.npz (written by the loop, not by the recorders) and
  ``CameraMount.place`` / ``Camera.K`` (the renderer's own camera), so a recorder that
  mislabels a frame, a stamp or a pose fails here.
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from matfly_core.loop import recordings
from matfly_core.vehicle.drone import body_pose
from matfly_core.loop.recordings import RecordingSink
from matfly_core.loop.recordings.background import BackgroundWriter, RecordingError
from matfly_core.loop.recordings.poses import matrix_from_quat, quat_from_matrix
from matfly_core.loop.recordings.rosbag import TOPICS, typestore
from matfly_core.loop.sim import FlightConfig, default_blocks, fly, write_flight
from matfly_core.vision import GroundTruthVision

DURATION = 2.0          # s: 41 frames at 20 Hz, ground-truth vision (fast)


@pytest.fixture(scope="module")
def flight(tmp_path_factory):
    out = tmp_path_factory.mktemp("rec") / "flight"
    cfg = FlightConfig(vision="ground_truth", duration=DURATION, record=("rerun", "rosbag"))
    res = write_flight(cfg, out, video=False, replay=False, plot=False)
    log = dict(np.load(out / "log.npz"))
    return out, res, log


def _bag_messages(folder):
    from rosbags.rosbag2 import Reader
    ts = typestore()
    msgs: dict = {}
    with Reader(folder) as reader:
        for conn, t, raw in reader.messages():
            msgs.setdefault(conn.topic, []).append((t, ts.deserialize_cdr(raw, conn.msgtype)))
    return msgs


def _pose_of(tr, q):
    T = np.eye(4)
    T[:3, :3] = matrix_from_quat((q.x, q.y, q.z, q.w))
    T[:3, 3] = (tr.x, tr.y, tr.z)
    return T


# ----------------------------------------------------------------------------- formats
def test_record_names_are_checked():
    with pytest.raises(ValueError, match="unknown recording format 'mp4'; allowed: rerun, rosbag"):
        FlightConfig(record=("mp4",))
    assert FlightConfig(record="rosbag,rerun").record == ("rerun", "rosbag")
    assert FlightConfig().record == ()


def test_quaternions_match_scipy():
    """quat_from_matrix against scipy's Rotation (an independent implementation), near
    180 degrees too, and back."""
    from scipy.spatial.transform import Rotation
    mats = list(Rotation.random(200, random_state=4).as_matrix())
    mats += [np.diag([1.0, -1.0, -1.0]), np.diag([-1.0, 1.0, -1.0]), np.diag([-1.0, -1.0, 1.0])]
    for R in mats:
        q = np.array(quat_from_matrix(R))
        ref = Rotation.from_matrix(R).as_quat()
        assert min(np.abs(q - ref).max(), np.abs(q + ref).max()) < 1e-12
        assert np.allclose(matrix_from_quat(q), R, atol=1e-12)


# ----------------------------------------------------------------------------- rosbag
def test_bag_folder_is_what_ros2_bag_leaves(flight):
    import yaml
    out, res, log = flight
    meta = yaml.safe_load((out / "rosbag" / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["storage_identifier"] == "mcap"
    assert [f["path"] for f in meta["files"]] == [p.name for p in (out / "rosbag").glob("*.mcap")]
    n = len(log["t"])
    topics = {t["topic_metadata"]["name"]: t for t in meta["topics_with_message_count"]}
    assert set(topics) == set(TOPICS) | {f"/cars/{c}/pose" for c in log["car_names"]}
    for name, t in topics.items():
        assert t["message_count"] == (1 if name == "/tf_static" else n), name
    assert meta["message_count"] == sum(t["message_count"] for t in topics.values())


def test_bag_topics_match_the_log(flight):
    """rosbags' reader: every frame's stamps, CameraInfo.k, the TF chain, odometry, the
    boxes and the selector's source against log.npz and the flight's camera."""
    out, res, log = flight
    msgs = _bag_messages(out / "rosbag")
    n = len(log["t"])
    t_ns = np.round(log["t"] * 1e9).astype(np.int64)
    cam, mount = res.blocks.camera, res.blocks.mount
    for topic, items in msgs.items():
        if topic != "/tf_static":
            stamps = [t for t, _ in items]
            assert stamps == list(t_ns), topic                       # the bag's log time
            hdr = [m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for _, m in items if hasattr(m, "header")]
            assert hdr in ([], list(t_ns)), topic                   # the messages' own stamps
    for _, ci in msgs["/camera/camera_info"]:
        assert np.array_equal(np.asarray(ci.k).reshape(3, 3), cam.K)
        assert (ci.width, ci.height) == (cam.width, cam.height) and ci.header.frame_id == "camera_optical_frame"
        assert np.allclose(np.asarray(ci.p).reshape(3, 4)[:, :3], cam.K)
    (_, static), = msgs["/tf_static"]
    (tf_bc,) = static.transforms
    assert (tf_bc.header.frame_id, tf_bc.child_frame_id) == ("base_link", "camera_optical_frame")
    T_bc = _pose_of(tf_bc.transform.translation, tf_bc.transform.rotation)
    for k, (_, m) in enumerate(msgs["/tf"]):
        tfs = {(tf.header.frame_id, tf.child_frame_id): tf for tf in m.transforms}
        tf_wb = tfs[("map", "base_link")]
        T_wb = _pose_of(tf_wb.transform.translation, tf_wb.transform.rotation)
        T_wb_log = body_pose(log["drone_state"][k])
        assert np.abs(T_wb - T_wb_log).max() < 1e-6
        assert np.abs(T_wb @ T_bc - mount.place(cam, T_wb_log).pose).max() < 1e-6     # map -> camera
        for j, c in enumerate(log["car_names"]):
            tf_c = tfs[("map", str(c))]
            assert np.abs(_pose_of(tf_c.transform.translation, tf_c.transform.rotation)[:3, 3]
                          - log["cars_position"][k, j]).max() < 1e-6
    for k, (_, od) in enumerate(msgs["/drone/odometry"]):
        s = log["drone_state"][k]
        R = body_pose(s)[:3, :3]
        lin = od.twist.twist.linear
        assert np.abs(R @ [lin.x, lin.y, lin.z] - s[3:6]).max() < 1e-9          # twist in base_link
        ang = od.twist.twist.angular
        assert np.abs(np.array([ang.x, ang.y, ang.z]) - s[9:12]).max() < 1e-12
        assert (od.header.frame_id, od.child_frame_id) == ("map", "base_link")
    for k, (_, det) in enumerate(msgs["/vision/detections"]):
        est = log["box_estimate"][k]
        if np.isfinite(est[0]):
            (d,) = det.detections
            b = d.bbox
            assert np.allclose([b.center.position.x - b.size_x / 2, b.center.position.y - b.size_y / 2,
                                b.size_x, b.size_y], est)
            assert d.id == log["source"][k]
        else:
            assert det.detections == []
    for k, (_, gt) in enumerate(msgs["/vision/ground_truth"]):
        ids = {d.id: d for d in gt.detections}
        for j, c in enumerate(log["car_names"]):
            bt = log["boxes_truth"][k, j]
            assert (str(c) in ids) == bool(np.isfinite(bt[0]))
    ev = [(m.vector.x, m.vector.y) for _, m in msgs["/vision/distance_vector"]]
    assert np.allclose(np.array(ev), np.column_stack([log["e_u"], log["e_v"]]), equal_nan=True)
    ref = [(m.pose.position.x, m.pose.position.y, m.pose.position.z) for _, m in msgs["/control/reference"]]
    assert np.allclose(ref, log["reference"][:, :3])
    assert len(msgs["/camera/image/compressed"]) == n


def test_mcap_container_reads_with_the_mcap_package(flight):
    """The .mcap on its own, with the mcap package (not rosbags): a summary (the file was
    closed), ros2msg schemas, cdr channels, per-topic counts and log times."""
    from mcap.reader import make_reader
    out, res, log = flight
    (path,) = (out / "rosbag").glob("*.mcap")
    n = len(log["t"])
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None and summary.statistics.message_count == n * (len(TOPICS) - 1 +
                                                                                 len(log["car_names"])) + 1
        schemas = {s.name: s for s in summary.schemas.values()}
        assert "vision_msgs/msg/Detection2DArray" in schemas and "sensor_msgs/msg/CameraInfo" in schemas
        assert all(s.encoding == "ros2msg" for s in schemas.values())
        assert all(c.message_encoding == "cdr" for c in summary.channels.values())
        times: dict = {}
        for _schema, channel, message in reader.iter_messages():
            times.setdefault(channel.topic, []).append(message.log_time)
    t_ns = list(np.round(log["t"] * 1e9).astype(np.int64))
    for topic, ts in times.items():
        assert ts == (t_ns[:1] if topic == "/tf_static" else t_ns), topic
    # a CameraInfo straight from the container, decoded with rosbags' CDR reader
    with open(path, "rb") as f:
        raw = next(m.data for _s, c, m in make_reader(f).iter_messages(topics=["/camera/camera_info"]))
    ci = typestore().deserialize_cdr(raw, "sensor_msgs/msg/CameraInfo")
    assert np.array_equal(np.asarray(ci.k).reshape(3, 3), res.blocks.camera.K)


def test_bag_messages_are_the_bytes_rosbags_serialises(flight):
    """The bag's messages are serialised by the book's own CDR writer (:mod:`.cdr`); the
    second implementation is rosbags': every message of the bag, read by rosbags'
    deserialiser and serialised again by rosbags, gives the same bytes (alignment, string
    and sequence lengths, field order). Empty sequences and a non-ASCII string too."""
    from rosbags.rosbag2 import Reader
    from matfly_core.loop.recordings.cdr import CdrWriter
    from matfly_core.loop.recordings.rosbag import _detections
    out, res, log = flight
    ts = typestore()
    counts: dict = {}
    with Reader(out / "rosbag") as reader:
        for conn, _t, raw in reader.messages():
            again = ts.serialize_cdr(ts.deserialize_cdr(raw, conn.msgtype), conn.msgtype)
            assert bytes(again) == bytes(raw), conn.topic
            counts[conn.topic] = counts.get(conn.topic, 0) + 1
    assert set(counts) >= set(TOPICS)
    T = ts.types
    stamp = T["builtin_interfaces/msg/Time"](sec=3, nanosec=5)
    empty = T["vision_msgs/msg/Detection2DArray"](
        header=T["std_msgs/msg/Header"](stamp=stamp, frame_id="camera_optical_frame"), detections=[])
    assert _detections(3_000_000_005, []) == bytes(ts.serialize_cdr(empty, empty.__msgtype__))
    w = CdrWriter()
    w.string("détecteur: voiture")
    msg = T["std_msgs/msg/String"](data="détecteur: voiture")
    assert w.bytes() == bytes(ts.serialize_cdr(msg, msg.__msgtype__))


def test_foxglove_layout_names_topics_of_the_bag(flight):
    out, res, log = flight
    text = (out / "foxglove_layout.json").read_text()
    lay = json.loads(text)
    assert set(lay["configById"]) >= {"Image!matfly", "3D!matfly"}
    img = lay["configById"]["Image!matfly"]["imageMode"]
    topics = set(TOPICS) | {f"/cars/{c}/pose" for c in log["car_names"]}
    assert img["imageTopic"] in topics and img["calibrationTopic"] in topics and set(img["annotations"]) <= topics
    for cfg in lay["configById"].values():
        for p in cfg.get("paths", []):
            assert p["value"].split(".")[0] in topics, p


# ----------------------------------------------------------------------------- rerun
def test_rerun_file_matches_the_log(flight):
    """rerun's own reader: one image, transform and box row a frame on the flight_time
    timeline; the Pinhole's K; the world -> drone -> camera chain; the boxes."""
    from rerun.chunk import RrdReader
    out, res, log = flight
    n = len(log["t"])
    rows: dict = {}
    static: dict = {}
    for chunk in RrdReader(out / "flight.rrd").stream():
        rb = chunk.to_record_batch()
        d = {name: col for name, col in zip(rb.schema.names, rb.columns)}
        (static if chunk.is_static else rows).setdefault(chunk.entity_path, []).append(d)

    def column(entity, name):
        out_ = []
        for d in rows[entity]:
            out_ += d[name].cast("int64").to_pylist() if name == "flight_time" else d[name].to_pylist()
        return out_

    img = "/world/drone/camera/image"
    t_ns = list(np.round(log["t"] * 1e9).astype(np.int64))
    for entity in ("/world/drone", img, f"{img}/box_estimate", f"{img}/box_truth", "/plots/standoff_m"):
        assert column(entity, "flight_time") == t_ns, entity
        assert column(entity, "frame") == list(range(n)), entity
    cam, mount = res.blocks.camera, res.blocks.mount
    pin = {name: col for d in static["/world/drone/camera"] for name, col in d.items()}   # mount + Pinhole
    K = np.asarray(pin["Pinhole:image_from_camera"].to_pylist()[0][0]).reshape(3, 3).T   # column-major
    assert np.allclose(K, cam.K, rtol=1e-7)                                             # float32
    T_bc = np.eye(4)
    T_bc[:3, :3] = matrix_from_quat(pin["Transform3D:quaternion"].to_pylist()[0][0])
    T_bc[:3, 3] = pin["Transform3D:translation"].to_pylist()[0][0]
    q = column("/world/drone", "Transform3D:quaternion")
    p = column("/world/drone", "Transform3D:translation")
    for k in range(n):
        T_wb = np.eye(4)
        T_wb[:3, :3] = matrix_from_quat(q[k][0])
        T_wb[:3, 3] = p[k][0]
        T_wb_log = body_pose(log["drone_state"][k])
        scale = max(1.0, np.abs(T_wb_log[:3, 3]).max())
        # Rerun keeps transforms as float32: equal to float32 rounding (2^-24 relative)
        assert np.abs(T_wb - T_wb_log).max() < 1e-6 * scale
        assert np.abs(T_wb @ T_bc - mount.place(cam, T_wb_log).pose).max() < 1e-6 * scale
    for name, key in (("box_estimate", "box_estimate"), ("box_truth", "box_truth")):
        c = column(f"{img}/{name}", "Boxes2D:centers")
        h = column(f"{img}/{name}", "Boxes2D:half_sizes")
        for k in range(n):
            b = log[key][k]
            if np.isfinite(b[0]):
                (cx, cy), (hx, hy) = c[k][0], h[k][0]
                assert np.allclose([cx - hx, cy - hy, 2 * hx, 2 * hy], b, atol=1e-4)
            else:
                assert not c[k]
    blobs = column(img, "EncodedImage:blob")
    assert len(blobs) == n and bytes(blobs[0][0][:2]) == b"\xff\xd8"            # JPEG


def test_read_gives_the_log_from_every_format(flight):
    out, res, log = flight
    n = len(log["t"])
    bag, rrd = recordings.read(out / "rosbag", images=True), recordings.read(out / "flight.rrd", images=True)
    assert recordings.read(out)["format"] == "rosbag"
    for r in (bag, rrd):
        assert len(r["t"]) == n and np.allclose(r["t"], log["t"], atol=1e-12)
        assert np.abs(r["drone_state"] - log["drone_state"]).max() < 1e-9
        assert np.allclose(r["box_estimate"], log["box_estimate"], equal_nan=True, atol=1e-4)
        assert np.allclose(r["box_truth"], log["box_truth"], equal_nan=True, atol=1e-4)
        assert list(r["source"]) == list(log["source"])
        assert np.allclose(r["e_u"], log["e_u"], equal_nan=True) and np.allclose(r["reference"], log["reference"])
        assert np.allclose(r["cars_position"], log["cars_position"], rtol=1e-6, atol=1e-5)
        assert r["images"].shape == (n, res.config.height, res.config.width, 3)
        assert np.array_equal(r["K"], res.blocks.camera.K)
    assert np.array_equal(bag["rotor_speeds"], rrd["rotor_speeds"], equal_nan=True)
    assert np.isnan(bag["rotor_speeds"][0]).all() and (bag["rotor_speeds"][1:] > 0).all()
    assert np.array_equal(bag["images"], rrd["images"])                  # the same JPEG in both
    with pytest.raises(ValueError, match="no recording at"):
        recordings.read(out / "log.npz")


# ----------------------------------------------------------------------------- early ends
class _RaisesAt(GroundTruthVision):
    """Ground-truth vision that raises ``exc`` at frame ``k`` (a block failing mid-flight,
    or Ctrl-C)."""

    def __init__(self, k: int, exc: type = RuntimeError) -> None:
        self.k, self.n, self.exc = k, 0, exc

    def observe(self, frame, target_id):
        if self.n == self.k:
            raise self.exc(f"block failed at frame {self.k}")
        self.n += 1
        return super().observe(frame, target_id)


class _Blind(GroundTruthVision):
    """Ground-truth vision that sees nothing from frame 5 on (the flight ends "lost_target")."""

    def __init__(self) -> None:
        self.n = 0

    def observe(self, frame, target_id):
        self.n += 1
        obs = super().observe(frame, target_id)
        return obs if self.n <= 5 else type(obs)(None, "none", "looked away")


@pytest.mark.parametrize("exc", [RuntimeError, KeyboardInterrupt])
def test_a_block_that_raises_leaves_readable_recordings(tmp_path, exc):
    from matfly_core.loop.sim import Blocks
    cfg = FlightConfig(vision="ground_truth", duration=DURATION, record=("rerun", "rosbag"))
    with pytest.raises(exc, match="block failed at frame 7"):
        write_flight(cfg, tmp_path / "f", blocks=Blocks(vision=_RaisesAt(7, exc)), video=False, replay=False,
                     plot=False)
    assert not (tmp_path / "f" / "log.npz").exists()
    for path in (tmp_path / "f" / "rosbag", tmp_path / "f" / "flight.rrd"):
        r = recordings.read(path)
        assert len(r["t"]) == 7 and np.allclose(r["t"], np.arange(7) * cfg.vision_dt), path
    from matfly_core.common.io import read_marker
    assert read_marker(tmp_path / "f")["command"] == "fly"          # the next flight there may replace it
    short = cfg.with_(duration=0.5, record=("rerun",))
    write_flight(short, tmp_path / "f", video=False, replay=False, plot=False)
    assert not (tmp_path / "f" / "rosbag").exists() and len(recordings.read(tmp_path / "f" / "flight.rrd")["t"]) == 11


def test_a_lost_target_ends_the_recordings_with_the_flight(tmp_path):
    from matfly_core.loop.sim import Blocks
    cfg = FlightConfig(vision="ground_truth", duration=6.0, lost_timeout_s=0.5, record=("rerun", "rosbag"))
    res = write_flight(cfg, tmp_path / "f", blocks=Blocks(vision=_Blind()), video=False, replay=False, plot=False)
    assert res.status == "lost_target"
    log = np.load(tmp_path / "f" / "log.npz")
    for path in (tmp_path / "f" / "rosbag", tmp_path / "f" / "flight.rrd"):
        r = recordings.read(path)
        assert len(r["t"]) == len(log["t"]) == 16 and np.allclose(r["t"], log["t"])     # 5 seen + 0.5 s


class _FailsAt:
    path = "somewhere.bin"

    def __init__(self, k):
        self.k, self.n, self.closed = k, 0, False

    def __call__(self, sample):
        if self.n == self.k:
            raise OSError(28, "No space left on device")
        self.n += 1

    def close(self):
        self.closed = True


def test_a_failing_writer_stops_the_flight_with_one_line(tmp_path):
    cfg = FlightConfig(vision="ground_truth", duration=DURATION)
    bad = _FailsAt(3)
    with pytest.raises(RecordingError) as err:
        with RecordingSink([BackgroundWriter(bad, "disk")]) as sink:
            fly(cfg, default_blocks(cfg), sinks=[sink])
    msg = str(err.value)
    assert "\n" not in msg and "the disk recording (somewhere.bin) failed" in msg and "No space left" in msg
    assert bad.closed and bad.n == 3


def test_a_writer_process_that_fails_stops_the_flight_with_one_line():
    """The recorders run in a process of their own: a failure there reaches the loop the
    same way, one line naming the recorder."""
    from matfly_core.loop.recordings.process import ProcessWriter, RecorderSpec
    cfg = FlightConfig(vision="ground_truth", duration=DURATION)
    with pytest.raises(RecordingError) as err:
        with RecordingSink([ProcessWriter([RecorderSpec("disk", _FailsAt, (3,), "somewhere.bin")],
                                          (cfg.height, cfg.width, 3))]) as sink:
            fly(cfg, default_blocks(cfg), sinks=[sink])
    msg = str(err.value)
    assert "\n" not in msg and "the disk recording (somewhere.bin) failed: OSError" in msg and "No space left" in msg


class _Digests:
    """A recorder that writes each frame's index, the SHA-256 of its raw image and of its
    JPEG to ``path`` (one line a frame), slowly, so that the loop waits on the queue."""

    def __init__(self, path, delay):
        self.path, self.delay, self.lines = path, delay, []

    def __call__(self, sample):
        import hashlib
        import time
        time.sleep(self.delay)
        self.lines.append(f"{sample.k} {hashlib.sha256(sample.image.tobytes()).hexdigest()} "
                          f"{hashlib.sha256(sample.jpeg()).hexdigest()}")

    def close(self):
        self.path.write_text("\n".join(self.lines) + "\n")


def test_the_writer_process_gets_every_frame_as_the_loop_made_it(tmp_path):
    """The raw images cross to the writer's process through shared memory (a ring of
    queue + 2 slots, reused every few frames here): each frame the child saw, and the JPEG
    it encoded, are the loop's own (compared with hashes of the loop's images and
    ``encode_jpeg`` in this process), in order, with a writer slower than the loop; two
    recorders in the one process see the same frames."""
    import hashlib

    from matfly_core.loop.recordings.process import ProcessWriter, RecorderSpec
    from matfly_core.loop.recordings.stream import encode_jpeg
    cfg = FlightConfig(vision="ground_truth", duration=1.0)
    ours = []

    class Keep:
        def __call__(self, s):
            ours.append(f"{s.k} {hashlib.sha256(s.image.tobytes()).hexdigest()} "
                        f"{hashlib.sha256(encode_jpeg(s.image)).hexdigest()}")

        def close(self):
            pass

    specs = [RecorderSpec("a", _Digests, (tmp_path / "a.txt", 0.01)), RecorderSpec("b", _Digests, (tmp_path / "b.txt", 0.0))]
    writer = ProcessWriter(specs, (cfg.height, cfg.width, 3), maxsize=2)
    with RecordingSink([Keep(), writer]) as sink:
        fly(cfg, default_blocks(cfg), sinks=[sink])
    assert len(ours) == 21
    assert (tmp_path / "a.txt").read_text().splitlines() == ours == (tmp_path / "b.txt").read_text().splitlines()
    assert set(writer.cpu_s) == {"a", "b"} and writer.elapsed_s == {"a": None, "b": None}


def test_a_writer_started_ahead_of_its_flight_writes_it(tmp_path, monkeypatch):
    """``prestart`` (the ``fly`` command starts the writer before the scenario is loaded): the
    flight's writers are that process (its pid), and its recordings read back whole; a writer
    started for other recorders is stopped and writes nothing, one no flight takes as well."""
    from matfly_core.loop.recordings import process
    cfg = FlightConfig(vision="ground_truth", duration=1.0, record=("rerun", "rosbag"))
    shape = (cfg.height, cfg.width, 3)
    process.prestart(("rerun", "rosbag", "video"), shape)
    ahead = process._PRESTARTED
    used = []
    writers_for = process.writers_for
    monkeypatch.setattr(process, "writers_for", lambda *a, **k: used.extend(writers_for(*a, **k)) or used)
    write_flight(cfg, tmp_path / "f", video=True, replay=False, plot=False)
    assert [w._proc.pid for w in used] == [ahead._proc.pid] and process._PRESTARTED is None
    log = dict(np.load(tmp_path / "f" / "log.npz"))
    for fmt in ("rerun", "rosbag"):
        assert np.allclose(recordings.read(tmp_path / "f" / recordings.FILE_NAMES[fmt])["t"], log["t"], rtol=0, atol=1e-9), fmt
    assert (tmp_path / "f" / "onboard.mp4").stat().st_size > 0
    # started for other recorders: stopped, never written
    used.clear()
    process.prestart(("rerun",), shape)
    ahead = process._PRESTARTED
    write_flight(cfg.with_(record=("rosbag",)), tmp_path / "g", video=False, replay=False, plot=False)
    assert used[0]._proc.pid != ahead._proc.pid and not ahead._proc.is_alive()
    assert not (tmp_path / "g" / "flight.rrd").exists() and (tmp_path / "g" / "rosbag").is_dir()
    # a frame size other than the flight's: not that writer either
    process.prestart(("rosbag",), (shape[0] + 2, shape[1], 3))
    ahead = process._PRESTARTED
    used.clear()
    write_flight(cfg.with_(record=("rosbag",)), tmp_path / "h", video=False, replay=False, plot=False)
    assert used[0]._proc.pid != ahead._proc.pid and not ahead._proc.is_alive()
    # no flight comes
    process.prestart(("rosbag",), shape)
    ahead = process._PRESTARTED
    process.discard_prestarted()
    assert not ahead._proc.is_alive() and process._PRESTARTED is None


def test_a_failing_fly_command_stops_the_processes_it_started(tmp_path):
    """``fly`` starts its writer and drawing processes after its arguments are checked and
    before the scenario is loaded: a detector file that does not parse fails after that, and
    leaves no process and no folder."""
    import multiprocessing
    from matfly_core.cli import main
    from matfly_core.loop import after_flight
    from matfly_core.loop.recordings import process
    bad = tmp_path / "bad.xml"
    bad.write_text("not xml", encoding="utf-8")
    assert main(["fly", "--detector", str(bad), "--duration", "1", "--record", "rosbag", "--quiet",
                 "--out", str(tmp_path / "f")]) == 2
    assert process._PRESTARTED is None and after_flight._PRESTARTED is None
    assert not [p for p in multiprocessing.active_children() if p.name.startswith("matfly-")]
    assert not (tmp_path / "f").exists()


def test_frame_ring_bad_input():
    from matfly_core.loop.recordings.frame_ring import FrameRing
    with pytest.raises(ValueError, match="at least 3 slots, not 2"):
        FrameRing(2, (4, 5, 3))
    ring = FrameRing(3, (4, 5, 3))
    with pytest.raises(ValueError, match=r"shape \(4, 6, 3\) does not fit the ring's \(4, 5, 3\)"):
        ring.write(np.zeros((4, 6, 3), np.uint8))
    frames = [np.full((4, 5, 3), i, np.uint8) for i in range(4)]
    assert [ring.write(f) for f in frames] == [0, 1, 2, 0]
    assert (ring.read(0) == 3).all() and (ring.read(1) == 1).all()


def test_sinks_see_every_frame_in_order():
    """The writers get one sample a frame of the loop (sample_from_record of its FrameRecord),
    checked against the log and the camera mount of the same flight."""
    cfg = FlightConfig(vision="ground_truth", duration=1.0)
    seen = []

    class Collect:
        def __call__(self, s):
            seen.append(s)

        def close(self):
            seen.append("closed")

    with RecordingSink([Collect()]) as sink:
        res = fly(cfg, default_blocks(cfg), sinks=[sink])
    assert seen[-1] == "closed"
    frames = seen[:-1]
    assert [s.k for s in frames] == list(range(len(res.log["t"])))
    s = frames[5]
    assert s.image.dtype == np.uint8 and s.image.shape == (cfg.height, cfg.width, 3)
    assert np.allclose(s.T_world_camera, s.T_world_body @ res.blocks.mount.T_body_camera)
    assert math.isclose(s.t, res.log["t"][5]) and s.drone_state == tuple(res.log["drone_state"][5])
    assert np.allclose(s.T_world_body, body_pose(res.log["drone_state"][5]))
    assert np.allclose(s.K, res.blocks.camera.K)
    assert np.allclose(s.car_poses[:, :3, 3], res.log["cars_position"][5])
    assert np.allclose(s.reference, res.log["reference"][5])
    assert all(math.isnan(w) for w in frames[0].rotor_speeds)          # no command before the first frame
    assert all(w > 0 for w in s.rotor_speeds)


# ----------------------------------------------------------------------------- sweeps
def test_a_sweep_keeps_a_bag_per_run_under_its_run_id(tmp_path):
    """``sweep --record rosbag``: every run's folder (out/runs/<run id>/) holds its bag
    next to its log, and the bag reads back as that run's flight."""
    import subprocess
    import sys

    from matfly_core.sweep import Grid
    out = tmp_path / "study"
    grid = "seed=0,1 vision=ground_truth duration=1"
    r = subprocess.run([sys.executable, "-m", "matfly_core", "sweep", "--grid", grid, "--out", str(out),
                        "--workers", "1", "--no-dashboard", "--record", "rosbag", "--quiet"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    runs = Grid.parse(grid).runs()
    assert len(runs) == 2
    for run in runs:
        folder = out / "runs" / run.run_id
        log = np.load(folder / "log.npz")
        bag = recordings.read(folder / "rosbag")
        assert bag["info"]["config"]["seed"] == run.config.seed
        assert np.allclose(bag["t"], log["t"], atol=1e-12)
        assert np.abs(bag["drone_state"] - log["drone_state"]).max() < 1e-9
        assert not (folder / "flight.rrd").exists()


def test_same_flight_same_bag_bytes(tmp_path):
    """The bag is a function of the flight: two runs of one configuration write the same
    bytes (the .rrd is not: Rerun stamps its chunks with time-based ids)."""
    cfg = FlightConfig(vision="ground_truth", duration=1.0, record=("rosbag",))
    for name in ("a", "b"):
        write_flight(cfg, tmp_path / name, video=False, replay=False, plot=False)
    for f in ("rosbag/rosbag.mcap", "rosbag/metadata.yaml", "foxglove_layout.json"):
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes(), f


def test_fly_command_records_and_names_a_failing_writer(tmp_path, capsys, monkeypatch):
    from matfly_core import cli
    from matfly_core.loop.recordings import rerun as rerun_recorder
    out = tmp_path / "f"
    args = ["fly", "--vision", "ground_truth", "--duration", "1", "--no-replay", "--no-video", "--quiet",
            "--record", "rerun,rosbag", "--out", str(out)]
    assert cli.main(args) == 0
    assert recordings.read(out / "flight.rrd")["format"] == "rerun" and (out / "foxglove_layout.json").is_file()
    assert cli.main(args[:-4] + ["--record", "rerun,mp4", "--out", str(tmp_path / "g")]) == 2
    assert "unknown recording format 'mp4'; allowed: rerun, rosbag" in capsys.readouterr().err
    assert not (tmp_path / "g").exists()

    def full_disk(self, sample):
        raise OSError(28, "No space left on device")

    # the writer process is forked from this one, so the patched recorder is the one that runs there
    monkeypatch.setattr(rerun_recorder.RerunRecorder, "__call__", full_disk)
    assert cli.main(args[:-1] + [str(tmp_path / "h")]) == 1
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("error: the rerun recording") and "No space left" in err
    assert recordings.read(tmp_path / "h" / "rosbag")["format"] == "rosbag"      # the other one stays whole


def test_image_markers_outline_both_boxes(flight):
    """/camera/image_markers: one LINE_LIST a frame, 4 segments a box and the distance
    vector from the principal point to the estimate's centre."""
    out, res, log = flight
    msgs = _bag_messages(out / "rosbag")
    K = res.blocks.camera.K
    for k, (_, m) in enumerate(msgs["/camera/image_markers"]):
        assert m.type == 2 and m.header.frame_id == "camera_optical_frame"             # LINE_LIST
        pts = np.array([(p.x, p.y) for p in m.points])
        n_boxes = int(np.isfinite(log["box_truth"][k, 0])) + int(np.isfinite(log["box_estimate"][k, 0]))
        has_vec = bool(np.isfinite(log["box_estimate"][k, 0]))
        assert len(pts) == 8 * n_boxes + 2 * has_vec and len(m.outline_colors) == len(pts)
        if has_vec:
            x, y, w, h = log["box_estimate"][k]
            assert np.allclose(pts[-2:], [(K[0, 2], K[1, 2]), (x + w / 2, y + h / 2)])


def test_a_flight_is_the_same_with_one_or_two_opencv_threads():
    """write_flight flies with OpenCV on one thread while its writers have the other core
    (``common.opencv_threads``): a cascade flight's boxes, decisions and states are those of
    the same flight on two threads (the thread count is a choice of speed only), and the
    count before is restored."""
    import cv2

    from matfly_core.common.opencv_threads import opencv_threads
    cfg = FlightConfig(vision="cascade", duration=3.0)
    blocks = default_blocks(cfg)
    before = cv2.getNumThreads()
    logs = []
    for n in (1, 2):
        with opencv_threads(n):
            assert cv2.getNumThreads() == n
            logs.append(fly(cfg, default_blocks(cfg, blocks)).log)
        assert cv2.getNumThreads() == before
    for key in ("box_estimate", "source", "drone_state", "reference", "detection"):
        a, b = np.asarray(logs[0][key]), np.asarray(logs[1][key])
        assert np.array_equal(a, b, equal_nan=a.dtype.kind == "f"), key
    with pytest.raises(ValueError, match="integer >= 1, not 0"):
        with opencv_threads(0):
            pass
