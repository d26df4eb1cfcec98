from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.preset import Preset
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.fluid_spec import FluidSpec
    from ..models.hand_spec import HandSpec
    from ..models.numerics_spec import NumericsSpec
    from ..models.object_spec import ObjectSpec
    from ..models.tank_spec import TankSpec


T = TypeVar("T", bound="SceneSpec")


@_attrs_define
class SceneSpec:
    """A whole scene file.

    Attributes:
        dimension (int | Unset): Spatial dimension, default 2. A 3D scene (`"dimension": 3`) is a `super::Scene3dSpec`
            (since 0.4.6), checked, and simulated on the grid by the command line (since 0.4.7). Default: 2.
        duration_s (float | Unset): Longest simulated time (s), default 2.0. The run ends earlier at contact. Default:
            2.0.
        fluid (FluidSpec | Unset): The water.
        hand (HandSpec | None | Unset): The hand; absent means no hand.
        numerics (NumericsSpec | Unset): Numerical settings; every one has a physically chosen default.
        object_ (None | ObjectSpec | Unset): The object; absent means a plain tank (validation cases).
        preset (None | Preset | Unset): A resolution preset (`fast`, `standard`, `accurate`); when given it sets
            `fluid.spacing` and `numerics.cfl` (see `SceneSpec::with_resolution_written_out`).
        tank (TankSpec | Unset): The tank `[0, width] x [0, height]` (m), default 1 x 1.
    """

    dimension: int | Unset = 2
    duration_s: float | Unset = 2.0
    fluid: FluidSpec | Unset = UNSET
    hand: HandSpec | None | Unset = UNSET
    numerics: NumericsSpec | Unset = UNSET
    object_: None | ObjectSpec | Unset = UNSET
    preset: None | Preset | Unset = UNSET
    tank: TankSpec | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.hand_spec import HandSpec  # noqa: PLC0415
        from ..models.object_spec import ObjectSpec  # noqa: PLC0415

        dimension = self.dimension

        duration_s = self.duration_s

        fluid: dict[str, Any] | Unset = UNSET
        if not isinstance(self.fluid, Unset):
            fluid = self.fluid.to_dict()

        hand: dict[str, Any] | None | Unset
        if isinstance(self.hand, Unset):
            hand = UNSET
        elif isinstance(self.hand, HandSpec):
            hand = self.hand.to_dict()
        else:
            hand = self.hand

        numerics: dict[str, Any] | Unset = UNSET
        if not isinstance(self.numerics, Unset):
            numerics = self.numerics.to_dict()

        object_: dict[str, Any] | None | Unset
        if isinstance(self.object_, Unset):
            object_ = UNSET
        elif isinstance(self.object_, ObjectSpec):
            object_ = self.object_.to_dict()
        else:
            object_ = self.object_

        preset: None | str | Unset
        if isinstance(self.preset, Unset):
            preset = UNSET
        elif isinstance(self.preset, Preset):
            preset = self.preset.value
        else:
            preset = self.preset

        tank: dict[str, Any] | Unset = UNSET
        if not isinstance(self.tank, Unset):
            tank = self.tank.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if dimension is not UNSET:
            field_dict["dimension"] = dimension
        if duration_s is not UNSET:
            field_dict["duration_s"] = duration_s
        if fluid is not UNSET:
            field_dict["fluid"] = fluid
        if hand is not UNSET:
            field_dict["hand"] = hand
        if numerics is not UNSET:
            field_dict["numerics"] = numerics
        if object_ is not UNSET:
            field_dict["object"] = object_
        if preset is not UNSET:
            field_dict["preset"] = preset
        if tank is not UNSET:
            field_dict["tank"] = tank

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.fluid_spec import FluidSpec  # noqa: PLC0415
        from ..models.hand_spec import HandSpec  # noqa: PLC0415
        from ..models.numerics_spec import NumericsSpec  # noqa: PLC0415
        from ..models.object_spec import ObjectSpec  # noqa: PLC0415
        from ..models.tank_spec import TankSpec  # noqa: PLC0415

        d = dict(src_dict)
        dimension = d.pop("dimension", UNSET)

        duration_s = d.pop("duration_s", UNSET)

        _fluid = d.pop("fluid", UNSET)
        fluid: FluidSpec | Unset
        if isinstance(_fluid, Unset):
            fluid = UNSET
        else:
            fluid = FluidSpec.from_dict(_fluid)

        def _parse_hand(data: object) -> HandSpec | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                hand_type_0 = HandSpec.from_dict(data)

                return hand_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(HandSpec | None | Unset, data)

        hand = _parse_hand(d.pop("hand", UNSET))

        _numerics = d.pop("numerics", UNSET)
        numerics: NumericsSpec | Unset
        if isinstance(_numerics, Unset):
            numerics = UNSET
        else:
            numerics = NumericsSpec.from_dict(_numerics)

        def _parse_object_(data: object) -> None | ObjectSpec | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                object_type_0 = ObjectSpec.from_dict(data)

                return object_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ObjectSpec | Unset, data)

        object_ = _parse_object_(d.pop("object", UNSET))

        def _parse_preset(data: object) -> None | Preset | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                preset_type_0 = Preset(data)

                return preset_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Preset | Unset, data)

        preset = _parse_preset(d.pop("preset", UNSET))

        _tank = d.pop("tank", UNSET)
        tank: TankSpec | Unset
        if isinstance(_tank, Unset):
            tank = UNSET
        else:
            tank = TankSpec.from_dict(_tank)

        scene_spec = cls(
            dimension=dimension,
            duration_s=duration_s,
            fluid=fluid,
            hand=hand,
            numerics=numerics,
            object_=object_,
            preset=preset,
            tank=tank,
        )

        return scene_spec
