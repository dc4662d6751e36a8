"""One visible set of options: help() lists each with its default and meaning, a misspelt one is named."""

import pydoc

import pytest
from helpers import coverage_problems, straight_strip

import quadlayer_cad as ql
from quadlayer_cad.core.options import STACK_OPTIONS, MeshOptions

OPTIONS = [name for name in MeshOptions.__dataclass_fields__]


@pytest.mark.parametrize("function", [ql.mesh_face, ql.mesh_strip, ql.mesh_faces])
def test_help_lists_every_option_with_its_default_and_meaning(function):
    text = pydoc.render_doc(function, renderer=pydoc.plaintext)
    allowed = STACK_OPTIONS if function is ql.mesh_faces else OPTIONS
    for name in allowed:
        assert f"{name}=" in text.split("Options")[1], name  # in the list, with its default and meaning
        assert f"{name}: " in text.split(")")[0] or f"{name}:" in text  # and in the signature
    for name in set(OPTIONS) - set(allowed):
        assert f"    {name}=" not in text


@pytest.mark.parametrize("typo, closest", [("layer", "layers"), ("widht_threshold", "width_threshold"), ("grade", "grading"),
                                           ("max_layer", "max_layers"), ("towards", "toward")])
def test_a_misspelt_option_names_the_closest(typo, closest):
    g1, g2 = straight_strip()
    with pytest.raises(ql.OptionError, match=f"no option '{typo}'; did you mean '{closest}'"):
        ql.mesh_strip(g1, g2, size=1.0, **{typo: 2})


def test_options_are_checked_once_and_frozen():
    options = MeshOptions(layers=3, bias="1.2", toward="both")
    assert options.bias == 1.2 and options.toward is ql.Toward.BOTH
    with pytest.raises(AttributeError):
        options.layers = 2  # frozen
    assert options.but(layers=2).layers == 2
    with pytest.raises(ql.OptionError, match="layers must be a whole number"):
        options.but(layers=0)


def test_the_same_options_give_the_same_mesh_by_name_and_as_an_object():
    from quadlayer_cad.core.sides import StripSides
    from quadlayer_cad.core.strip import mesh_sides

    g1, g2 = straight_strip()
    by_name = ql.mesh_strip(g1, g2, size=1.0, layers=3, bias=1.3, toward="gamma2")
    by_object = mesh_sides(StripSides.from_curves(g1, g2), 1.0, MeshOptions(layers=3, bias=1.3, toward="gamma2"))
    assert (by_name.nodes == by_object.nodes).all()


def test_a_cadquery_sketch_is_meshed_by_its_faces_whatever_it_selects():
    import cadquery as cq

    plain = ql.mesh_face(cq.Sketch().rect(30, 2), size=1.0)
    selected = ql.mesh_face(cq.Sketch().rect(30, 2).vertices(), size=1.0)
    assert (plain.nodes == selected.nodes).all()
    channel = cq.Sketch().rect(30, 4).push([(0, 1)]).rect(28, 2.1, mode="s")  # a U channel with sharp bends
    assert coverage_problems(ql.mesh_face(channel, size=1.0), channel) == []
