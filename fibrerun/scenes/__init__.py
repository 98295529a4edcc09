"""Scenes: one simulation of one fibre, read from YAML, validated and resolved."""

from fibrerun.scenes.resolve import ResolvedScene, load_scene, resolve_scene, validate_scene
from fibrerun.scenes.schema import EFFECTS, Scene
from fibrerun.scenes.yamlio import SceneError

__all__ = ["EFFECTS", "ResolvedScene", "Scene", "SceneError", "load_scene", "resolve_scene", "validate_scene"]
