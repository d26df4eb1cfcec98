from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.fluid_3d_spec import Fluid3DSpec
    from ..models.hand_3d_spec import Hand3DSpec
    from ..models.numerics_3d_spec import Numerics3DSpec
    from ..models.object_3d_spec import Object3DSpec
    from ..models.tank_3d_spec import Tank3DSpec


T = TypeVar("T", bound="Scene3DSpec")


@_attrs_define
class Scene3DSpec:
    """A whole 3D scene file.

    Attributes:
        dimension (int): Must be 3.
        contact_gap_m (float | Unset): The run ends when a finger's surface comes within this gap of the object (m),
            default `crate::scene::DEFAULT_CONTACT_GAP_M`, as in 2D. A scene whose fingers start this close is refused.
            Default: 0.02.
        duration_s (float | Unset): Longest simulated time (s), default 2.0. The run ends earlier at contact. Default:
            2.0.
        fluid (Fluid3DSpec | Unset): The water, filling the tank.
        hand (Hand3DSpec | None | Unset): The hand; absent means no hand.
        numerics (Numerics3DSpec | Unset): How a 3D scene is stepped.
        object_ (None | Object3DSpec | Unset): The object; absent means a plain tank.
        tank (Tank3DSpec | Unset): The tank: a closed box from the origin to `[width, height, depth]` (m), default 0.6 m
            each way (the object's size times three).
    """

    dimension: int
    contact_gap_m: float | Unset = 0.02
    duration_s: float | Unset = 2.0
    fluid: Fluid3DSpec | Unset = UNSET
    hand: Hand3DSpec | None | Unset = UNSET
    numerics: Numerics3DSpec | Unset = UNSET
    object_: None | Object3DSpec | Unset = UNSET
    tank: Tank3DSpec | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.hand_3d_spec import Hand3DSpec  # noqa: PLC0415
        from ..models.object_3d_spec import Object3DSpec  # noqa: PLC0415

        dimension = self.dimension

        contact_gap_m = self.contact_gap_m

        duration_s = self.duration_s

        fluid: dict[str, Any] | Unset = UNSET
        if not isinstance(self.fluid, Unset):
            fluid = self.fluid.to_dict()

        hand: dict[str, Any] | None | Unset
        if isinstance(self.hand, Unset):
            hand = UNSET
        elif isinstance(self.hand, Hand3DSpec):
            hand = self.hand.to_dict()
        else:
            hand = self.hand

        numerics: dict[str, Any] | Unset = UNSET
        if not isinstance(self.numerics, Unset):
            numerics = self.numerics.to_dict()

        object_: dict[str, Any] | None | Unset
        if isinstance(self.object_, Unset):
            object_ = UNSET
        elif isinstance(self.object_, Object3DSpec):
            object_ = self.object_.to_dict()
        else:
            object_ = self.object_

        tank: dict[str, Any] | Unset = UNSET
        if not isinstance(self.tank, Unset):
            tank = self.tank.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "dimension": dimension,
            }
        )
        if contact_gap_m is not UNSET:
            field_dict["contact_gap_m"] = contact_gap_m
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
        if tank is not UNSET:
            field_dict["tank"] = tank

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.fluid_3d_spec import Fluid3DSpec  # noqa: PLC0415
        from ..models.hand_3d_spec import Hand3DSpec  # noqa: PLC0415
        from ..models.numerics_3d_spec import Numerics3DSpec  # noqa: PLC0415
        from ..models.object_3d_spec import Object3DSpec  # noqa: PLC0415
        from ..models.tank_3d_spec import Tank3DSpec  # noqa: PLC0415

        d = dict(src_dict)
        dimension = d.pop("dimension")

        contact_gap_m = d.pop("contact_gap_m", UNSET)

        duration_s = d.pop("duration_s", UNSET)

        _fluid = d.pop("fluid", UNSET)
        fluid: Fluid3DSpec | Unset
        if isinstance(_fluid, Unset):
            fluid = UNSET
        else:
            fluid = Fluid3DSpec.from_dict(_fluid)

        def _parse_hand(data: object) -> Hand3DSpec | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                hand_type_0 = Hand3DSpec.from_dict(data)

                return hand_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Hand3DSpec | None | Unset, data)

        hand = _parse_hand(d.pop("hand", UNSET))

        _numerics = d.pop("numerics", UNSET)
        numerics: Numerics3DSpec | Unset
        if isinstance(_numerics, Unset):
            numerics = UNSET
        else:
            numerics = Numerics3DSpec.from_dict(_numerics)

        def _parse_object_(data: object) -> None | Object3DSpec | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                object_type_0 = Object3DSpec.from_dict(data)

                return object_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Object3DSpec | Unset, data)

        object_ = _parse_object_(d.pop("object", UNSET))

        _tank = d.pop("tank", UNSET)
        tank: Tank3DSpec | Unset
        if isinstance(_tank, Unset):
            tank = UNSET
        else:
            tank = Tank3DSpec.from_dict(_tank)

        scene_3d_spec = cls(
            dimension=dimension,
            contact_gap_m=contact_gap_m,
            duration_s=duration_s,
            fluid=fluid,
            hand=hand,
            numerics=numerics,
            object_=object_,
            tank=tank,
        )

        return scene_3d_spec
