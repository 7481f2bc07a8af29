"""Recordings from a lab's own data: a ROS 1 / ROS 2 bag (read with ``rosbags``, no ROS needed) or a
CSV file, mapped by a small TOML file into the recordings layout ``wb offline --data`` reads.

The mapping names the streams (docs/import.md): per agent of the domain's ``[recordings] agents``,
its tool pose and jaw (bag topics; or CSV columns ``position``, ``orientation``, ``jaw``), and two
annotation streams: ``action`` (a label: the action of the segment that starts at its time; the label
``end`` ends the last segment) and ``fluents`` (the ground fluents true from its time on, separated
by spaces or ``;``). Each segment gets the fluents of the last annotation at or before its start and
the 96 coefficients of the real layout: per agent block the degree-5 polynomial fits (numpy.polyfit,
highest degree first) of position x, y, z, the 4 orientation values and the jaw over the segment's
normalised time; block 1 is the one agent that moves in the segment, else the agents in the
domain's order; a block with too few samples to fit is zeros, as in the real recordings. Labels and
fluents are checked against the domain where they are read (CSV line and column, or bag topic and
message), and the written folder is read back with :func:`~workbench.data.loaders.load_execution`.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import clingo
import numpy as np

from workbench.choices import IMPORT_FORMATS
from workbench.data.loaders import COEFFS_FILE, COEFFS_PER_SEGMENT, FLUENTS_FILE, load_execution
from workbench.data.model import Execution, normalise_action
from workbench.domain import Domain, _read_toml, _toml_line, load_domain
from workbench.errors import BadInputError, Position
from workbench.io import write_bytes_atomic, write_text_atomic
from workbench.textio import read_text

__all__ = ["ImportMapping", "AgentStreams", "Event", "build_recording", "Streams", "read_mapping", "read_csv", "read_bag", "import_recording",
           "END_LABEL", "FORMATS"]

#: The ``action`` annotation that ends the last segment (otherwise the last kinematic sample does).
END_LABEL = "end"
FORMATS = IMPORT_FORMATS
SIGNALS = 8  # position x, y, z; orientation (4 values); jaw
DEGREE = 5
BLOCKS = COEFFS_PER_SEGMENT // (SIGNALS * (DEGREE + 1))
#: An agent moves in a segment when its tool travels this far (m) or its jaw turns this much (rad).
MOVED_PATH = 0.002
MOVED_JAW = 0.1


@dataclass(frozen=True)
class AgentStreams:
    """Where one agent's kinematics are: bag topics (``pose``, ``jaw``) or CSV columns."""

    name: str
    pose: str | None = None
    jaw: str | None = None
    position: tuple[str, ...] = ()
    orientation: tuple[str, ...] = ()


@dataclass(frozen=True)
class ImportMapping:
    """A mapping file, read: the annotation streams, the time column (CSV) and each agent's streams."""

    path: Path
    action: str
    fluents: str
    time: str | None
    agents: tuple[AgentStreams, ...]


@dataclass
class Event:
    """An annotation at ``time`` (seconds): a label or a state, and where it was read."""

    time: float
    text: str
    where: Position


@dataclass
class Streams:
    """What a source holds, in seconds: per agent the sample times and (samples × 8) signals, and
    the annotations."""

    kinematics: dict[str, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)
    actions: list[Event] = field(default_factory=list)
    fluents: list[Event] = field(default_factory=list)


def read_mapping(path: str | Path, domain: Domain | None = None) -> ImportMapping:
    """The mapping file at ``path``; a missing key or an agent not of the domain names its line."""
    path = Path(path)
    domain = domain or load_domain()
    if not path.is_file():
        raise BadInputError.missing_file(path, "mapping file")
    config, text = _read_toml(path)

    def where(table: str, key: str | None = None) -> Position:
        return Position(str(path), _toml_line(text, table, key))

    streams = config.get("streams")
    if not isinstance(streams, dict):
        raise BadInputError("[streams] is missing: it names the action and fluents annotations", Position(str(path)))
    for key in ("action", "fluents"):
        if not isinstance(streams.get(key), str):
            raise BadInputError(f"[streams] {key} must name a topic or column", where("streams", key))
    agents_table = config.get("agents")
    if not isinstance(agents_table, dict) or not agents_table:
        raise BadInputError("[agents.NAME] tables are missing: one per agent, with its pose and jaw",
                            Position(str(path)))
    agents: list[AgentStreams] = []
    for name, table in agents_table.items():
        if name not in domain.agents:
            raise BadInputError(f"{name} is no agent of the {domain.name} domain's recordings "
                                f"({', '.join(domain.agents)})", where(f"agents.{name}"))
        if not isinstance(table, dict):
            raise BadInputError(f"[agents.{name}] must be a table", where(f"agents.{name}"))
        position, orientation = table.get("position", []), table.get("orientation", [])
        if not (isinstance(position, list) and isinstance(orientation, list)) or \
                (position and len(position) != 3) or (orientation and len(orientation) != 4):
            raise BadInputError(f"[agents.{name}] position takes 3 columns and orientation 4",
                                where(f"agents.{name}"))
        agents.append(AgentStreams(name, table.get("pose"), table.get("jaw"), tuple(map(str, position)),
                                   tuple(map(str, orientation))))
    missing = [a for a in domain.agents if a not in {s.name for s in agents}]
    if missing:
        raise BadInputError(f"no [agents.{missing[0]}] table (the recordings have one block per agent)",
                            Position(str(path)))
    time = streams.get("time")
    return ImportMapping(path, streams["action"], streams["fluents"], time if isinstance(time, str) else None,
                         tuple(agents))


# --- sources -------------------------------------------------------------------------------------
def read_csv(path: str | Path, mapping: ImportMapping) -> Streams:
    """A CSV file with a header row: the mapping's time column (s), kinematic columns, annotations."""
    path = Path(path)
    if mapping.time is None:
        raise BadInputError("[streams] time must name the CSV's time column", Position(str(mapping.path)))
    lines = read_text(path, "CSV file").splitlines(keepends=True)
    reader = csv.reader(lines)
    rows: list[tuple[int, list[str]]] = []  # (physical line where the row starts, cells)
    for row in reader:
        rows.append((reader.line_num - (sum(cell.count("\n") for cell in row)), row))
    if not rows:
        raise BadInputError("empty CSV file", Position(str(path)))
    header = [name.strip() for name in rows[0][1]]
    wanted = [mapping.time, mapping.action, mapping.fluents]
    for agent in mapping.agents:
        if not agent.position:
            raise BadInputError(f"[agents.{agent.name}] needs position (3 columns) for a CSV source",
                                Position(str(mapping.path)))
        wanted += [*agent.position, *agent.orientation, *([agent.jaw] if agent.jaw else [])]
    absent = [name for name in wanted if name not in header]
    if absent:
        raise BadInputError(f"no column {absent[0]!r} (the header has {', '.join(header)})", Position(str(path), 1))
    index = {name: header.index(name) for name in wanted}
    streams = Streams()
    samples: dict[str, list[list[float]]] = {agent.name: [] for agent in mapping.agents}
    times: list[float] = []
    for line, row in rows[1:]:
        starts = _cell_columns(lines[line - 1])
        if not any(cell.strip() for cell in row):
            continue

        def cell(name: str) -> str:
            at = index[name]
            return row[at].strip() if at < len(row) else ""

        def number(name: str) -> float:
            text = cell(name)
            try:
                value = float(text)
            except ValueError:
                column = starts[index[name]] if index[name] < len(starts) else None
                raise BadInputError(f"{name} must be a number, not {text!r}", Position(str(path), line, column)) \
                    from None
            return value

        time = number(mapping.time)
        times.append(time)
        for agent in mapping.agents:
            orientation = [number(c) for c in agent.orientation] if agent.orientation else [0.0] * 4
            values = [number(c) for c in agent.position] + orientation + [number(agent.jaw) if agent.jaw else 0.0]
            samples[agent.name].append(values)
        for name, into in ((mapping.action, streams.actions), (mapping.fluents, streams.fluents)):
            if cell(name):
                column = starts[index[name]] if index[name] < len(starts) else None
                into.append(Event(time, cell(name), Position(str(path), line, column)))
    clock = np.asarray(times, dtype=float)
    for agent in mapping.agents:
        streams.kinematics[agent.name] = (clock, np.asarray(samples[agent.name], dtype=float).reshape(-1, SIGNALS))
    return streams


def _cell_columns(line: str) -> list[int]:
    """The 1-based column where each cell of a CSV line starts (commas inside quotes are no border)."""
    starts, quoted = [1], False
    for offset, char in enumerate(line):
        if char == '"':
            quoted = not quoted
        elif char == "," and not quoted:
            starts.append(offset + 2)
    return starts


def _pose(message: Any) -> list[float]:
    """Position and orientation of a Pose, PoseStamped or TransformStamped (by its fields)."""
    pose = getattr(message, "pose", None) or getattr(message, "transform", None) or message
    pose = getattr(pose, "pose", pose)  # PoseWithCovarianceStamped and the like
    position = getattr(pose, "position", None) or getattr(pose, "translation", None)
    orientation = getattr(pose, "orientation", None) or getattr(pose, "rotation", None)
    if position is None or orientation is None:
        raise ValueError("no position/orientation (a Pose, PoseStamped or TransformStamped)")
    return [float(position.x), float(position.y), float(position.z),
            float(orientation.x), float(orientation.y), float(orientation.z), float(orientation.w)]


def _jaw(message: Any) -> float:
    """A jaw angle: JointState's first position, or a Float32/Float64's data."""
    if hasattr(message, "position") and len(message.position):
        return float(message.position[0])
    if hasattr(message, "data") and not isinstance(message.data, str):
        return float(message.data)
    raise ValueError("no jaw angle (a JointState with a position, or a Float32/Float64)")


def read_bag(path: str | Path, mapping: ImportMapping) -> Streams:
    """A ROS 1 (``.bag``) or ROS 2 (folder with ``metadata.yaml``) bag; times are the bag's record
    times, in seconds."""
    try:
        from rosbags.highlevel import AnyReader
        from rosbags.typesys import Stores, get_typestore
    except ImportError:
        raise BadInputError("reading bags needs the rosbags package: pip install 'asp-task-workbench[ros]'") from None
    path = Path(path)
    topics: dict[str, tuple[str, str]] = {mapping.action: ("action", ""), mapping.fluents: ("fluents", "")}
    for agent in mapping.agents:
        if agent.pose is None:
            raise BadInputError(f"[agents.{agent.name}] needs pose (a topic) for a bag source",
                                Position(str(mapping.path)))
        topics[agent.pose] = ("pose", agent.name)
        if agent.jaw:
            topics[agent.jaw] = ("jaw", agent.name)
    poses: dict[str, list[tuple[float, list[float]]]] = {agent.name: [] for agent in mapping.agents}
    jaws: dict[str, list[tuple[float, float]]] = {agent.name: [] for agent in mapping.agents}
    streams = Streams()
    try:
        reader_context = AnyReader([path], default_typestore=get_typestore(Stores.ROS2_HUMBLE))
        with reader_context as reader:
            present = {c.topic for c in reader.connections}
            absent = [topic for topic in topics if topic not in present]
            if absent:
                raise BadInputError(f"no topic {absent[0]} in the bag (it has {', '.join(sorted(present))})",
                                    Position(str(path)))
            connections = [c for c in reader.connections if c.topic in topics]
            counts: dict[str, int] = {}
            for connection, stamp, raw in reader.messages(connections=connections):
                role, agent_name = topics[connection.topic]
                counts[connection.topic] = number = counts.get(connection.topic, 0) + 1
                where = Position(f"{path}[{connection.topic} #{number}]")
                message = reader.deserialize(raw, connection.msgtype)
                time = stamp / 1e9
                try:
                    if role == "pose":
                        poses[agent_name].append((time, _pose(message)))
                    elif role == "jaw":
                        jaws[agent_name].append((time, _jaw(message)))
                    else:
                        data = getattr(message, "data", None)
                        if not isinstance(data, str):
                            raise ValueError("annotations are std_msgs/String messages")
                        (streams.actions if role == "action" else streams.fluents).append(Event(time, data, where))
                except ValueError as error:
                    raise BadInputError(f"{connection.msgtype}: {error}", where) from None
    except BadInputError:
        raise
    except Exception as error:  # rosbags' own errors: not a bag, an unknown message type, a broken file
        raise BadInputError(f"cannot read the bag: {error}", Position(str(path))) from None
    for agent in mapping.agents:
        if not poses[agent.name]:
            raise BadInputError(f"no messages on {agent.pose}", Position(str(path)))
        clock = np.array([t for t, _ in poses[agent.name]])
        values = np.array([v for _, v in poses[agent.name]])
        jaw = np.zeros(len(clock))
        if jaws[agent.name]:
            jaw = np.interp(clock, [t for t, _ in jaws[agent.name]], [v for _, v in jaws[agent.name]])
        streams.kinematics[agent.name] = (clock, np.column_stack([values, jaw]))
    return streams


# --- the recording -------------------------------------------------------------------------------
def _atoms(event: Event) -> list[str]:
    """The atoms of an annotation, split at spaces, ``;`` or ``.`` outside parentheses."""
    atoms: list[str] = []
    current: list[str] = []
    depth = 0
    for char in event.text:
        if char in "([":
            depth += 1
        elif char in ")]":
            depth -= 1
        if depth == 0 and (char.isspace() or char in ";."):
            if current:
                atoms.append("".join(current))
            current = []
            continue
        current.append(char)
    if current:
        atoms.append("".join(current))
    return atoms


def _symbol(text: str, event: Event) -> clingo.Symbol:
    try:
        symbol = clingo.parse_term(text, logger=lambda _code, _message: None)
    except RuntimeError:
        symbol = None
    if symbol is None or symbol.type != clingo.SymbolType.Function:
        raise BadInputError(f"not a ground atom: {text!r}", event.where)
    return symbol


def _state(event: Event, domain: Domain) -> tuple[str, ...]:
    dropped = tuple(domain.settings.get("recordings", {}).get("dropped", ()))
    fluents = []
    for text in _atoms(event):
        symbol = _symbol(text, event)
        if symbol.name in dropped:
            continue
        if symbol not in domain.fluents:
            raise BadInputError(f"{symbol} is not a fluent of the {domain.name} domain", event.where)
        fluents.append(str(symbol))
    return tuple(sorted(set(fluents)))


def _label(event: Event, domain: Domain) -> str:
    label = normalise_action(event.text, domain.actions)
    if _symbol(label, event) not in domain.actions:
        raise BadInputError(f"{event.text.strip()} is not a ground action of the {domain.name} domain", event.where)
    return label


def _fit(clock: np.ndarray, signals: np.ndarray, start: float, end: float, last: bool) -> tuple[np.ndarray, bool]:
    """One agent block (8 × 6 coefficients, zeros when too short) and whether the agent moved; a
    segment's samples run from its start to the next one's (excluded), the last one's to its end."""
    inside = (clock >= start) & ((clock <= end) if last else (clock < end))
    t, values = clock[inside], signals[inside]
    if len(t) <= DEGREE or t[-1] <= t[0]:
        return np.zeros(SIGNALS * (DEGREE + 1)), False
    tau = (t - t[0]) / (t[-1] - t[0])
    path = float(np.linalg.norm(np.diff(values[:, :3], axis=0), axis=1).sum())
    turn = float(np.abs(np.diff(values[:, 7])).sum())
    return np.polyfit(tau, values, DEGREE).T.reshape(-1), path > MOVED_PATH or turn > MOVED_JAW


def build_recording(streams: Streams, domain: Domain) -> tuple[str, np.ndarray]:
    """``fluents.txt`` text and the (segments × 96) coefficients of ``streams``."""
    if len(domain.agents) > BLOCKS:
        raise BadInputError(f"the recordings' layout has {BLOCKS} agent blocks; the domain has {len(domain.agents)}")
    actions = sorted(streams.actions, key=lambda event: event.time)
    fluents = sorted(streams.fluents, key=lambda event: event.time)
    ends = [event for event in actions if event.text.strip() == END_LABEL]
    starts = [event for event in actions if event.text.strip() != END_LABEL]
    if not starts:
        raise BadInputError("no action annotation: nothing to segment")
    last_sample = max(float(clock[-1]) for clock, _ in streams.kinematics.values())
    end_time = ends[-1].time if ends else last_sample
    blocks: list[str] = []
    rows: list[np.ndarray] = []

    def state_at(time: float) -> tuple[str, ...] | None:
        known = [event for event in fluents if event.time <= time + 1e-9]
        return _state(known[-1], domain) if known else None

    for number, event in enumerate(starts, 1):
        finish = starts[number].time if number < len(starts) else end_time
        state = state_at(event.time)
        if state is None:
            raise BadInputError(f"no fluents annotation at or before this action (t = {event.time:g} s)", event.where)
        blocks.append("\n".join([f"TIMESTEP {number}", *state, _label(event, domain)]))
        fits = {agent: _fit(clock, signals, event.time, finish, number == len(starts))
                for agent, (clock, signals) in streams.kinematics.items()}
        moving = [agent for agent in domain.agents if fits[agent][1]]
        order = moving if len(moving) == 1 else []
        order += [agent for agent in domain.agents if agent not in order]
        row = np.zeros(COEFFS_PER_SEGMENT)
        block = SIGNALS * (DEGREE + 1)
        for k, agent in enumerate(order):
            row[k * block:(k + 1) * block] = fits[agent][0]
        rows.append(row)
    final = [event for event in fluents if event.time > starts[-1].time and event.time <= end_time + 1e-9]
    if final:  # the state the last segment ends in
        blocks.append("\n".join([f"TIMESTEP {len(starts) + 1}", *_state(final[-1], domain)]))
    return "\n".join(blocks) + "\n", np.vstack(rows)


def _format(source: Path, given: str) -> str:
    if given not in FORMATS:
        raise BadInputError(f"unknown format {given!r} (one of {', '.join(FORMATS)})")
    if given != "auto":
        return given
    if source.suffix.lower() == ".csv":
        return "csv"
    if source.suffix.lower() in (".bag", ".mcap", ".db3") or (source / "metadata.yaml").is_file():
        return "rosbag"
    raise BadInputError("cannot tell the source's format: a .csv file, a ROS 1 .bag or a ROS 2 bag folder "
                        "(or say --format)", Position(str(source)))


def import_recording(source: str | Path, mapping_file: str | Path, out: str | Path, domain: Domain | None = None,
                     source_format: str = "auto") -> Execution:
    """Write ``out/fluents.txt`` and ``out/coeffs.npy`` from a bag or CSV file (never over existing
    files) and return the recording as ``wb offline`` will read it."""
    source, out = Path(source), Path(out)
    domain = domain or load_domain()
    if not source.exists():
        raise BadInputError.missing_file(source, "source")
    kind = _format(source, source_format)
    mapping = read_mapping(mapping_file, domain)
    streams = read_csv(source, mapping) if kind == "csv" else read_bag(source, mapping)
    text, coeffs = build_recording(streams, domain)
    for name in (FLUENTS_FILE, COEFFS_FILE):
        if (out / name).exists():
            raise BadInputError("refusing to overwrite an existing file", Position(str(out / name)))
    buffer = io.BytesIO()
    np.save(buffer, coeffs, allow_pickle=False)
    write_text_atomic(out / FLUENTS_FILE, text)
    write_bytes_atomic(out / COEFFS_FILE, buffer.getvalue())
    return load_execution(out, domain=domain)

