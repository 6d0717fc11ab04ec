"""`eli look`: a PNG with the detections drawn, and one JSON line per object."""

from __future__ import annotations

import json

import cv2

from eli_kg.cli import main


def test_look_writes_the_picture_and_one_json_line_per_object(tmp_path, capsys):
    out = tmp_path / "fig16.png"
    assert main(["look", "--scene", "fig16", "--out", str(out), "--json"]) == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert sorted(r["id"] for r in lines) == ["advil_1", "advil_2", "aspirin", "tylenol"]
    for record in lines:
        assert set(record) == {"id", "color", "dominant", "table", "pixels", "bbox"}
        assert len(record["table"]) == 2 and len(record["bbox"]) == 4 and record["pixels"] > 100
    tylenol = next(r for r in lines if r["id"] == "tylenol")
    assert (tylenol["color"], tylenol["dominant"]) == ("white with a little red", "white")
    picture = cv2.imread(str(out))
    assert picture.shape == (480, 640, 3)
    # the outlines are drawn in purple on the tan table
    assert ((picture[:, :, 0] == 255) & (picture[:, :, 1] == 0) & (picture[:, :, 2] == 255)).any()


def test_look_without_json_prints_a_one_line_summary(tmp_path, capsys):
    assert main(["look", "--scene", "fig14_one", "--out", str(tmp_path / "one.png")]) == 0
    assert "1 object(s) in fig14_one" in capsys.readouterr().out


def test_an_unknown_scene_gets_a_clear_message_and_writes_nothing(tmp_path, capsys):
    out = tmp_path / "x.png"
    assert main(["look", "--scene", "no_such_scene", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "no scene 'no_such_scene'" in err and "fig16" in err
    assert not out.exists()


def test_an_output_that_is_not_a_png_or_has_no_folder_is_refused(tmp_path, capsys):
    assert main(["look", "--scene", "fig16", "--out", str(tmp_path / "x.jpg")]) == 2
    assert "must name a .png" in capsys.readouterr().err
    assert main(["look", "--scene", "fig16", "--out", str(tmp_path / "missing" / "x.png")]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_the_transfer_zone_box_surrounds_the_zone_as_the_camera_sees_it():
    from actuation.camera import CameraSpec

    from eli_kg.look_cli import transfer_zone_box

    camera = CameraSpec()
    box = transfer_zone_box(camera, (-0.16, -0.14), 0.06)
    assert box.contains(*camera.project((-0.16, -0.14, 0.0)))
    assert box.contains(*camera.project((-0.16 + 0.059, -0.14, 0.0)))
    assert not box.contains(*camera.project((-0.16 + 0.08, -0.14, 0.0)))
    assert 50 < box.width < 90 and 50 < box.height < 90  # 12 cm at about 5.7 pixels a cm
