"""``wb data import``: a bag written here with rosbags' own writer (ROS 2 and ROS 1), and a CSV file,
become a recording that ``wb offline --data`` learns from.

The bag's annotations are a plan of the ground truth (its states and actions), its kinematics one
known polynomial per segment for the acting agent, so the recording's blocks and coefficients are
known exactly.
"""

from __future__ import annotations

import json
from pathlib import Path

import clingo
import numpy as np
import pytest
from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.data.importer import import_recording
from workbench.data.loaders import parse_recording
from workbench.domain import Domain, load_domain
from workbench.planning import Plan, plan
from workbench.scenarios import load_scenario
from workbench.theory import load_theory

RATE = 20  # samples per second; each segment lasts one second
MAPPING = """[streams]
action = "/labels"
fluents = "/fluents"
{agents}"""


def _run(*arguments: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(app, list(arguments))
    return result.exit_code, result.stdout, result.stderr


def _mapping(tmp_path: Path, domain: Domain) -> Path:
    agents = "".join(f'\n[agents.{a}]\npose = "/{a}/measured_cp"\njaw = "/{a}/jaw/measured_js"\n' for a in domain.agents)
    path = tmp_path / "mapping.toml"
    path.write_text(MAPPING.format(agents=agents))
    return path


def _actor(action: str, domain: Domain) -> str:
    sorts = domain.argument_sorts(action) or ()
    arguments = [str(a) for a in clingo.parse_term(action).arguments]
    return next(a for a, sort in zip(arguments, sorts) if sort == domain.agent)


def _x(agent: int, acting: bool, tau: float) -> float:
    return 0.01 * agent + (0.05 * tau ** 2 if acting else 0.0)


def _write_bag(path: Path, planned: Plan, domain: Domain, ros1: bool = False) -> None:
    """The plan as a bag: per agent PoseStamped and JointState streams, String annotations."""
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS1_NOETIC if ros1 else Stores.ROS2_HUMBLE)
    types = store.types
    header, stamp_type = types["std_msgs/msg/Header"], types["builtin_interfaces/msg/Time"]
    pose, point, quaternion = (types["geometry_msgs/msg/Pose"], types["geometry_msgs/msg/Point"],
                               types["geometry_msgs/msg/Quaternion"])
    pose_stamped, joints, string = (types["geometry_msgs/msg/PoseStamped"], types["sensor_msgs/msg/JointState"],
                                    types["std_msgs/msg/String"])
    if ros1:
        from rosbags.rosbag1 import Writer as Writer1

        writer: object = Writer1(path)
        serialize = store.serialize_ros1
    else:
        from rosbags.rosbag2 import Writer as Writer2

        writer = Writer2(path, version=8)
        serialize = store.serialize_cdr

    def header_at(t: float, sequence: int) -> object:
        stamp = stamp_type(sec=int(t), nanosec=int(round((t % 1) * 1e9)))
        return header(seq=sequence, stamp=stamp, frame_id="") if ros1 else header(stamp=stamp, frame_id="")

    with writer as bag:  # type: ignore[attr-defined]
        connections = {}
        for agent in domain.agents:
            connections[agent] = (bag.add_connection(f"/{agent}/measured_cp", pose_stamped.__msgtype__, typestore=store),
                                  bag.add_connection(f"/{agent}/jaw/measured_js", joints.__msgtype__, typestore=store))
        labels = bag.add_connection("/labels", string.__msgtype__, typestore=store)
        fluents = bag.add_connection("/fluents", string.__msgtype__, typestore=store)

        def put(connection: object, t: float, message: object) -> None:
            bag.write(connection, int(round(t * 1e9)), serialize(message, connection.msgtype))  # type: ignore[attr-defined]

        for step, action in enumerate(planned.actions):
            put(fluents, step, string(data=" ".join(planned.states[step])))
            put(labels, step, string(data=action))
            actor = _actor(action, domain)
            for sample in range(RATE):
                t = step + sample / RATE
                for index, agent in enumerate(domain.agents):
                    position = point(x=_x(index, agent == actor, sample / RATE), y=0.0, z=0.1)
                    put(connections[agent][0], t, pose_stamped(header=header_at(t, sample), pose=pose(
                        position=position, orientation=quaternion(x=0.0, y=0.0, z=0.0, w=1.0))))
                    put(connections[agent][1], t, joints(header=header_at(t, sample), name=["jaw"],
                                                         position=np.array([0.5]), velocity=np.array([], dtype=float),
                                                         effort=np.array([], dtype=float)))
        end = float(len(planned.actions))
        put(fluents, end, string(data=" ".join(planned.states[-1])))
        put(labels, end, string(data="end"))


def _check_recording(folder: Path, planned: Plan, domain: Domain) -> None:
    recording = parse_recording(folder / "fluents.txt", domain)
    assert [b.label for b in recording.blocks] == planned.actions
    assert [b.context for b in recording.blocks] == [tuple(s) for s in planned.states[:-1]]
    assert recording.end == tuple(planned.states[-1])
    coeffs = np.load(folder / "coeffs.npy")
    assert coeffs.shape == (len(planned.actions), 96)
    last = (RATE - 1) / RATE  # a segment's samples reach 0.95 s: tau = t / 0.95
    for row, action in zip(coeffs, planned.actions):
        index = domain.agents.index(_actor(action, domain))
        # block 1 is the agent that moves; its x = 0.01 index + 0.05 (0.95 tau)^2, the jaw stays 0.5
        assert np.allclose(row[:6], [0, 0, 0, 0.05 * last ** 2, 0, 0.01 * index], atol=1e-9)
        assert np.allclose(row[42:48], [0, 0, 0, 0, 0, 0.5], atol=1e-9)


def test_a_ros2_bag_imports_into_a_recording_offline_learns_from(tmp_path: Path) -> None:
    domain = load_domain()
    planned = plan(load_scenario("full", domain).state)
    bag = tmp_path / "bag"
    _write_bag(bag, planned, domain)
    code, out, err = _run("data", "import", str(bag), "--mapping", str(_mapping(tmp_path, domain)),
                          "--out", str(tmp_path / "rec"), "--json")
    assert code == 0, err
    assert json.loads(out)["segments"] == len(planned.actions)
    _check_recording(tmp_path / "rec", planned, domain)
    code, out, err = _run("offline", "--data", str(tmp_path / "rec"), "--phi", "oracle", "--max-rule-length", "3",
                          "--workers", "1", "--out", str(tmp_path / "runs"), "--json")
    assert code == 0, err
    theory = load_theory([json.loads(out)["theory"]], domain)
    learned = {rule.head for rule in theory.by_role("precondition")}
    assert len(learned) >= 3 and theory.by_role("effect")


def test_a_ros1_bag_gives_the_same_recording(tmp_path: Path) -> None:
    domain = load_domain()
    planned = plan(load_scenario("scenario1", domain).state)
    _write_bag(tmp_path / "run.bag", planned, domain, ros1=True)
    import_recording(tmp_path / "run.bag", _mapping(tmp_path, domain), tmp_path / "rec", domain)
    _check_recording(tmp_path / "rec", planned, domain)
    code, _, err = _run("data", "import", str(tmp_path / "run.bag"), "--mapping", str(_mapping(tmp_path, domain)),
                        "--out", str(tmp_path / "rec"))
    assert code == 2 and "refusing to overwrite" in err


def _csv_mapping(tmp_path: Path, domain: Domain) -> Path:
    agents = "".join(f'\n[agents.{a}]\nposition = ["x{k}", "y{k}", "z{k}"]\njaw = "jaw{k}"\n'
                     for k, a in enumerate(domain.agents))
    path = tmp_path / "csv.toml"
    path.write_text('[streams]\ntime = "t"\naction = "action"\nfluents = "fluents"\n' + agents)
    return path


def _csv(tmp_path: Path, planned: Plan, domain: Domain, bad: tuple[int, str, str] | None = None) -> Path:
    """The plan's first three segments as CSV rows; ``bad`` = (line, column, text) replaces one cell."""
    columns = ["t", "action", "fluents"] + [f"{c}{k}" for k in range(len(domain.agents)) for c in ("x", "y", "z", "jaw")]
    lines = [",".join(columns)]
    for step, action in enumerate(planned.actions[:3]):
        actor = _actor(action, domain)
        for sample in range(RATE):
            cells = [f"{step + sample / RATE:.4f}", action if sample == 0 else "",
                     " ".join(planned.states[step]) if sample == 0 else ""]
            for k, agent in enumerate(domain.agents):
                cells += [f"{_x(k, agent == actor, sample / RATE):.6f}", "0", "0.1", "0.5"]
            if bad is not None and bad[0] == len(lines) + 1:
                cells[columns.index(bad[1])] = bad[2]
            lines.append(",".join(f'"{cell}"' if "," in cell else cell for cell in cells))
    path = tmp_path / "run.csv"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_a_csv_file_imports(tmp_path: Path) -> None:
    domain = load_domain()
    planned = plan(load_scenario("scenario1", domain).state)
    execution = import_recording(_csv(tmp_path, planned, domain), _csv_mapping(tmp_path, domain), tmp_path / "rec",
                                 domain)
    assert [s.label for s in execution.segments] == planned.actions[:3]
    assert [s.context for s in execution.segments] == [tuple(s) for s in planned.states[:3]]


@pytest.mark.parametrize("bad, message", [
    ((3, "x0", "fast"), ":3:10: x0 must be a number"),
    ((2, "action", "fly(psm1)"), ":2:8: fly(psm1) is not a ground action"),
])
def test_bad_csv_cells_are_located(tmp_path: Path, bad: tuple[int, str, str], message: str) -> None:
    domain = load_domain()
    planned = plan(load_scenario("scenario1", domain).state)
    source = _csv(tmp_path, planned, domain, bad)
    code, _, err = _run("data", "import", str(source), "--mapping", str(_csv_mapping(tmp_path, domain)),
                        "--out", str(tmp_path / "rec"))
    assert code == 2 and f"{source}{message}" in err and err.count("\n") <= 2
    assert not (tmp_path / "rec").exists()


def test_a_mapping_naming_an_unknown_agent_is_located(tmp_path: Path) -> None:
    mapping = tmp_path / "m.toml"
    mapping.write_text('[streams]\naction = "/a"\nfluents = "/f"\n\n[agents.robot7]\npose = "/p"\n')
    (tmp_path / "run.csv").write_text("t\n0\n")
    code, _, err = _run("data", "import", str(tmp_path / "run.csv"), "--mapping", str(mapping),
                        "--out", str(tmp_path / "rec"))
    assert code == 2 and f"{mapping}:5: robot7 is no agent" in err
