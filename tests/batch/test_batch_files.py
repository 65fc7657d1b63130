"""Batch files: blocks multiplied out in a fixed order, every key checked with an error that
names the file, the key and what was expected; the keys of the lessons say what counts."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from citydrive.batch.keys import lesson_key
from citydrive.batch.spec import BatchFileError, load_batch
from citydrive.batch.tasks import expand
from citydrive.lesson.catalogue import find_lesson, lesson_files
from citydrive.lesson.demonstrations import DEMONSTRATIONS
from citydrive.resources import data_folder

REPO = Path(__file__).resolve().parents[2]


def write(tmp_path: Path, document) -> Path:
    path = tmp_path / "batch.yaml"
    path.write_text(yaml.safe_dump(document), encoding="utf-8")
    return path


def test_blocks_multiply_their_axes_in_order_with_the_top_level_as_defaults(tmp_path):
    path = write(tmp_path, {
        "name": "Cohort", "duration_s": 30, "seeds": [1, 2],
        "blocks": [
            {"lessons": ["first-drive", "long-mixed"], "cars": ["civic", "focus"]},
            {"lessons": ["first-drive"], "seeds": [7], "misbehave": ["none", "speeding=20",
                                                                     ["no_indicator", "drift"]]},
        ],
    })  # fmt: skip
    batch = load_batch(path)
    assert batch.name == "Cohort" and len(batch.blocks) == 2
    tasks = expand(batch, tmp_path / "out")
    assert len(tasks) == 2 * 2 * 2 + 3
    first = [(t.lesson, t.spec.seed, t.spec.car) for t in tasks[:4]]
    assert first == [("first-drive", 1, "civic"), ("first-drive", 1, "focus"),
                     ("first-drive", 2, "civic"), ("first-drive", 2, "focus")]  # fmt: skip
    knobs = [t.spec.misbehave for t in tasks[8:]]
    assert knobs == [(), ("speeding=20",), ("no_indicator", "drift")]
    assert {t.spec.duration for t in tasks} == {30.0}
    assert {t.spec.traffic_seed for t in tasks[8:]} == {7}
    assert [t.position for t in tasks] == list(range(len(tasks)))
    assert len({t.key for t in tasks}) == len(tasks)
    assert len({t.folder for t in tasks}) == len(tasks)


def test_a_lesson_met_twice_runs_once(tmp_path):
    path = write(
        tmp_path,
        {"blocks": [{"lessons": ["first-drive"]}, {"lessons": ["first-drive"], "seeds": [1]}]},
    )
    assert len(expand(load_batch(path), tmp_path / "out")) == 1


@pytest.mark.parametrize(
    ("document", "key", "expected"),
    [
        ({"lessons": ["first-drive"], "colour": "red"}, "colour", "no such key"),
        ({"seeds": [1]}, "lessons", "'lessons' or 'networks' to be given"),
        ({"lessons": ["no-such-lesson"]}, "lessons", "a lesson name among first-drive"),
        ({"lessons": "first-drive"}, "lessons", "a non-empty list of lesson names"),
        ({"lessons": ["first-drive"], "seeds": [1, "two"]}, "seeds", "a list of whole numbers"),
        ({"lessons": ["first-drive"], "cars": ["lada"]}, "cars", "each among accent"),
        ({"lessons": ["first-drive"], "engines": ["steam"]}, "engines", "each among physics"),
        ({"lessons": ["first-drive"], "misbehave": ["fly"]}, "misbehave", "one of speeding"),
        ({"lessons": ["first-drive"], "duration_s": -3}, "duration_s", "a number of seconds > 0"),
        ({"lessons": ["first-drive"], "profile": "mars"}, "profile", "a marking scheme among"),
        ({"networks": ["zoo:atlantis"]}, "networks", "zoo:grid-turnarounds"),
        ({"networks": ["missing.net.xml"]}, "networks", "an existing SUMO network file"),
        ({"blocks": [{"lessons": ["first-drive"], "seeds": [1.5]}]}, "blocks[0].seeds", "whole"),
        ({"blocks": [{"lessons": ["first-drive"], "name": "x"}]}, "blocks[0].name", "no such"),
        ({"blocks": []}, "blocks", "a list of blocks"),
        ({"lessons": ["first-drive"], "set_pieces": [{"kind": "ufo"}]}, "set_pieces[0].kind",
         "one of"),
    ],
)  # fmt: skip
def test_a_bad_batch_file_is_refused_naming_the_file_the_key_and_what_was_expected(
    tmp_path, document, key, expected
):
    path = write(tmp_path, document)
    with pytest.raises(BatchFileError) as caught:
        load_batch(path)
    message = str(caught.value)
    assert message.startswith(f"{path}: key '{key}': expected ")
    assert expected in message


def test_a_missing_or_broken_batch_file_is_refused(tmp_path):
    with pytest.raises(BatchFileError, match="expected an existing batch file"):
        load_batch(tmp_path / "nothing.yaml")
    broken = tmp_path / "broken.yaml"
    broken.write_text("lessons: [first-drive\n", encoding="utf-8")
    with pytest.raises(BatchFileError, match="valid YAML"):
        load_batch(broken)


def test_the_key_follows_the_settings_and_the_files_bytes_not_their_place(tmp_path):
    spec = find_lesson("first-drive")
    key = lesson_key(spec)
    assert lesson_key(find_lesson("first-drive")) == key
    assert lesson_key(spec.with_overrides(seed=2)) != key
    assert lesson_key(spec.with_overrides(car="focus")) != key
    assert lesson_key(spec.with_overrides(duration=10.0)) != key
    assert lesson_key(spec.with_overrides(misbehave=("speeding=20",))) != key
    # The same files elsewhere (a moved checkout): the same key.
    city = shutil.copytree(data_folder("networks") / "artificial-city", tmp_path / "city")
    assert lesson_key(find_lesson(str(city / "lessons" / "first-drive.yaml"))) == key
    # Another network file's bytes: another key.
    net = city / "artificial-city.net.xml"
    net.write_text(net.read_text(encoding="utf-8") + "<!-- changed -->\n", encoding="utf-8")
    assert lesson_key(find_lesson(str(city / "lessons" / "first-drive.yaml"))) != key


def test_the_shipped_batch_files_are_valid(tmp_path):
    files = sorted((REPO / "batches").glob("*.yaml"))
    assert files, "batches/ ships batch files"
    for path in files:
        batch = load_batch(path)
        assert batch.blocks, path
        for block in batch.blocks:
            for lesson in block.lessons:
                assert lesson in lesson_files() or Path(lesson).is_file()


def test_the_rule_matrix_batch_file_holds_the_demonstrations_and_the_careful_lessons(tmp_path):
    tasks = expand(load_batch(REPO / "batches" / "rule-matrix.yaml"), tmp_path)
    demos = [task.spec for task in tasks[: len(DEMONSTRATIONS)]]
    assert demos == [demo.lesson_spec() for demo in DEMONSTRATIONS]
    careful = tasks[len(DEMONSTRATIONS) :]
    assert [task.spec for task in careful] == [find_lesson(name) for name in lesson_files()]
