from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.builtin_hand import BuiltinHand
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.finger_3d_spec import Finger3DSpec
    from ..models.palm_3d_spec import Palm3DSpec


T = TypeVar("T", bound="Hand3DSpec")


@_attrs_define
class Hand3DSpec:
    """The hand: a built-in one or explicit fingers, and the palm's pose.

    Attributes:
        builtin (BuiltinHand | None | Unset): A built-in hand (`five_finger`, `pinch`); leave out to give `fingers`.
        fingers (list[Finger3DSpec] | None | Unset): The fingers, when no `builtin` is named (1 to 8).
        palm (Palm3DSpec | Unset): The palm: a box from the wrist point along the approach direction, and its pose.
        start_ramp_s (float | Unset): Time over which the joint and palm speeds rise smoothly from rest (s), default
            0.05. Default: 0.05.
    """

    builtin: BuiltinHand | None | Unset = UNSET
    fingers: list[Finger3DSpec] | None | Unset = UNSET
    palm: Palm3DSpec | Unset = UNSET
    start_ramp_s: float | Unset = 0.05

    def to_dict(self) -> dict[str, Any]:
        builtin: None | str | Unset
        if isinstance(self.builtin, Unset):
            builtin = UNSET
        elif isinstance(self.builtin, BuiltinHand):
            builtin = self.builtin.value
        else:
            builtin = self.builtin

        fingers: list[dict[str, Any]] | None | Unset
        if isinstance(self.fingers, Unset):
            fingers = UNSET
        elif isinstance(self.fingers, list):
            fingers = []
            for fingers_type_0_item_data in self.fingers:
                fingers_type_0_item = fingers_type_0_item_data.to_dict()
                fingers.append(fingers_type_0_item)

        else:
            fingers = self.fingers

        palm: dict[str, Any] | Unset = UNSET
        if not isinstance(self.palm, Unset):
            palm = self.palm.to_dict()

        start_ramp_s = self.start_ramp_s

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if builtin is not UNSET:
            field_dict["builtin"] = builtin
        if fingers is not UNSET:
            field_dict["fingers"] = fingers
        if palm is not UNSET:
            field_dict["palm"] = palm
        if start_ramp_s is not UNSET:
            field_dict["start_ramp_s"] = start_ramp_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.finger_3d_spec import Finger3DSpec  # noqa: PLC0415
        from ..models.palm_3d_spec import Palm3DSpec  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_builtin(data: object) -> BuiltinHand | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                builtin_type_0 = BuiltinHand(data)

                return builtin_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BuiltinHand | None | Unset, data)

        builtin = _parse_builtin(d.pop("builtin", UNSET))

        def _parse_fingers(data: object) -> list[Finger3DSpec] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                fingers_type_0 = []
                _fingers_type_0 = data
                for fingers_type_0_item_data in _fingers_type_0:
                    fingers_type_0_item = Finger3DSpec.from_dict(fingers_type_0_item_data)

                    fingers_type_0.append(fingers_type_0_item)

                return fingers_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[Finger3DSpec] | None | Unset, data)

        fingers = _parse_fingers(d.pop("fingers", UNSET))

        _palm = d.pop("palm", UNSET)
        palm: Palm3DSpec | Unset
        if isinstance(_palm, Unset):
            palm = UNSET
        else:
            palm = Palm3DSpec.from_dict(_palm)

        start_ramp_s = d.pop("start_ramp_s", UNSET)

        hand_3d_spec = cls(
            builtin=builtin,
            fingers=fingers,
            palm=palm,
            start_ramp_s=start_ramp_s,
        )

        return hand_3d_spec
