"""candela.load, candela.Scene(dict), editing the document, and SceneError's messages."""
import numpy as np
import pytest

import candela
from conftest import SOURCE_DIR, two_material_document, sphere_mask


def test_load_reads_every_format_the_cli_reads():
    for path, fmt in [("scenes/cornell_box.json", "candela"),
                      ("tests/data/import/pbrt/include_main.pbrt", "pbrt-v4"),
                      ("tests/data/import/mitsuba/cornell/cornell-box.xml", "mitsuba3"),
                      ("tests/data/import/tungsten/all_primitives.json", "tungsten")]:
        scene = candela.load(str(SOURCE_DIR / path))
        assert scene.format == fmt
        assert "camera" in scene and "shapes" in scene
        scene.validate()


def test_the_document_is_a_dict_that_edits_change():
    scene = candela.Scene(two_material_document())
    assert scene["materials"]["red"]["albedo"] == [0.7, 0.1, 0.1]
    scene["materials"]["red"]["albedo"] = [0.2, 0.3, 0.4]
    assert scene.document["materials"]["red"]["albedo"] == [0.2, 0.3, 0.4]
    assert set(scene.keys()) == set(two_material_document().keys())


def test_scene_copies_the_dict_it_is_given():
    document = two_material_document()
    scene = candela.Scene(document)
    document["materials"]["red"]["albedo"] = [1, 1, 1]
    assert scene["materials"]["red"]["albedo"] == [0.7, 0.1, 0.1]


def test_editing_a_material_changes_exactly_its_pixels(two_materials):
    before = np.array(two_materials.render())
    two_materials["materials"]["red"]["albedo"] = [0.1, 0.5, 0.7]
    after = np.array(two_materials.render())
    inside, ambiguous = sphere_mask()
    changed = np.any(before != after, axis=2)
    assert 0 < inside.sum() < inside.size  # the sphere covers some pixels, not all
    clear = ~ambiguous
    np.testing.assert_array_equal(changed[clear], inside[clear])


def test_numpy_values_are_accepted_in_the_document(two_materials):
    two_materials["materials"]["red"]["albedo"] = np.array([0.3, 0.3, 0.3], dtype=np.float32)
    two_materials["render"]["spp"] = np.int64(2)
    image = two_materials.render()
    assert image.spp == 2


def test_a_bad_value_raises_scene_error_with_its_pointer(two_materials):
    two_materials["materials"]["red"]["albedo"] = [0.7, "x", 0.1]
    with pytest.raises(candela.SceneError) as error:
        two_materials.render()
    assert "/materials/red/albedo/1" in str(error.value)
    assert isinstance(error.value, ValueError)


def test_an_unknown_key_gets_the_loaders_did_you_mean(two_materials):
    two_materials["materials"]["red"]["albdo"] = [0.7, 0.1, 0.1]
    with pytest.raises(candela.SceneError, match=r"/materials/red/albdo.*did you mean 'albedo'"):
        two_materials.validate()


def test_a_value_json_cannot_hold_names_its_pointer(two_materials):
    two_materials["lights"][0]["position"] = {1, 2, 3}
    with pytest.raises(candela.SceneError, match=r"/lights/0/position: expected a JSON value"):
        two_materials.render()


def test_bad_settings_and_arguments_are_scene_errors(two_materials):
    with pytest.raises(candela.SceneError, match=r"/render/path/max_dpth"):
        two_materials.render(integrator="path", settings={"path": {"max_dpth": 3}})
    with pytest.raises(candela.SceneError, match=r"unknown integrator 'pth'.*path"):
        two_materials.render(integrator="pth")
    with pytest.raises(candela.SceneError, match=r"resolution"):
        two_materials.render(resolution=(0, 10))
    with pytest.raises(candela.SceneError, match=r"valid choices: embree"):
        two_materials.render(accel="octree")
    with pytest.raises(candela.SceneError, match=r"layer name 'albedo' is taken"):
        two_materials.render(integrator="path", lpe={"albedo": "L D E"})
    with pytest.raises(candela.SceneError):
        two_materials.render(integrator="path", paths="L D (")


def test_a_missing_file_is_a_scene_error(tmp_path):
    with pytest.raises(candela.SceneError, match="cannot open"):
        candela.load(str(tmp_path / "missing.json"))


def test_save_writes_a_file_the_loader_reads(two_materials, tmp_path):
    path = tmp_path / "saved.json"
    two_materials.save(str(path))
    again = candela.load(str(path))
    assert np.array_equal(np.asarray(again.render()), np.asarray(two_materials.render()))


def test_integrators_lists_the_registry_with_settings():
    names = [i["name"] for i in candela.integrators()]
    for expected in ["local", "whitted", "path", "radiosity", "photon", "sppm"]:
        assert expected in names
    path = next(i for i in candela.integrators() if i["name"] == "path")
    strategy = next(s for s in path["settings"] if s["key"] == "strategy")
    assert strategy["type"] == "str" and strategy["default"] == "mis"
    assert strategy["choices"] == ["mis", "light", "bsdf"]  # path.cpp's schema
    rr_depth = next(s for s in path["settings"] if s["key"] == "rr_depth")
    assert (rr_depth["default"], rr_depth["min"], rr_depth["max"]) == (3, 0, 1 << 20)
    assert path["light_path_expressions"] is True
