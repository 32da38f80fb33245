"""Image files for model requests: inside their folder, PNG or JPEG by their bytes, or refused."""

from __future__ import annotations

import json

import pytest

from cors.benchmark.describe import DescriberError, images_from_render_dir
from cors.maps.images import media_type, read_image, resolve_image

PNG = b"\x89PNG\r\n\x1a\n" + bytes(16)
JPEG = b"\xff\xd8\xff\xe0" + bytes(16)


def test_media_type_is_read_from_the_signature():
    assert media_type(PNG) == "image/png" and media_type(JPEG) == "image/jpeg"
    assert (
        media_type(b"GIF89a") is None and media_type(b"\x89PN") is None and media_type(b"") is None
    )


def test_read_image_returns_the_bytes_of_an_image_inside_the_root(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "r.png").write_bytes(PNG)
    assert read_image("a/r.png", tmp_path) == PNG


@pytest.mark.parametrize("name", ["/etc/passwd", "../../../etc/hostname", "", "a\0b", 7, None])
def test_read_image_refuses_paths_out_of_the_root_and_non_text(tmp_path, name):
    with pytest.raises(ValueError, match="outside|printable text"):
        read_image(name, tmp_path)


def test_resolve_image_names_a_missing_or_non_image_file(tmp_path):
    (tmp_path / "notes.png").write_text("not an image")
    assert "no image file 'gone.png'" in resolve_image("gone.png", tmp_path)[1]
    assert "is not a PNG or JPEG file" in resolve_image("notes.png", tmp_path)[1]
    assert resolve_image(str(tmp_path), tmp_path)[0] is None  # the folder itself is no file


def render_dir(tmp_path, files):
    (tmp_path / "index.json").write_text(
        json.dumps({"scenarios": {"s1": {"wet": {"images": [{"file": f} for f in files]}}}})
    )
    return tmp_path


def test_the_describer_reads_only_images_inside_the_render_directory(tmp_path):
    (tmp_path / "wet.png").write_bytes(PNG)
    assert images_from_render_dir(render_dir(tmp_path, ["wet.png"]), "s1") == {"wet": [PNG]}
    for bad, why in [
        ("/etc/passwd", "leads outside"),
        ("../../etc/hostname", "leads outside"),
        ("index.json", "not a PNG or JPEG"),
    ]:
        with pytest.raises(DescriberError, match=why):
            images_from_render_dir(render_dir(tmp_path, [bad]), "s1")


def test_a_malformed_render_index_is_a_describer_error(tmp_path):
    (tmp_path / "index.json").write_text("[" * 1000)
    with pytest.raises(DescriberError, match="render index"):
        images_from_render_dir(tmp_path, "s1")
    (tmp_path / "index.json").write_text('{"scenarios": [1, 2]}')
    with pytest.raises(DescriberError, match="not a render index"):
        images_from_render_dir(tmp_path, "s1")


def test_a_folder_of_render_directories_gives_each_scenario_from_the_one_that_lists_it(tmp_path):
    from cors.benchmark.viewer import render_index

    for env, scenario in (("hospital", "h1"), ("shop", "s1")):
        d = tmp_path / env
        d.mkdir()
        (d / f"{env}.png").write_bytes(PNG)
        (d / "index.json").write_text(
            json.dumps({"scenarios": {scenario: {"wet": {"images": [{"file": f"{env}.png"}]}}}})
        )
    assert images_from_render_dir(tmp_path, "s1") == {"wet": [PNG]}
    assert render_index(tmp_path) == {
        ("h1", "wet"): [str(tmp_path / "hospital" / "hospital.png")],
        ("s1", "wet"): [str(tmp_path / "shop" / "shop.png")],
    }
    nowhere = r"\(in 2 render directories\) has no images of scenario w1"
    with pytest.raises(DescriberError, match=nowhere):
        images_from_render_dir(tmp_path, "w1")
