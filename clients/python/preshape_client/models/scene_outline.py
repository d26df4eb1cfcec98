from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="SceneOutline")


@_attrs_define
class SceneOutline:
    """Polygons of a scene at one instant (m, world frame).

    Attributes:
        hand (list[list[list[float]]]): The hand's bars (palm, then left and right proximal and distal links), four
            corners each.
        tank (list[float]):
        time_s (float):
        object_ (list[list[float]] | None | Unset): The object's outline, counter-clockwise (a circle sampled at 64
            points).
        object_cog (list[float] | None | Unset): The object's centre of gravity.
        tips (list[list[float]] | None | Unset): The fingertips (left, right).
        water_top (float | None | Unset): The water's surface height, when there is a free surface.
    """

    hand: list[list[list[float]]]
    tank: list[float]
    time_s: float
    object_: list[list[float]] | None | Unset = UNSET
    object_cog: list[float] | None | Unset = UNSET
    tips: list[list[float]] | None | Unset = UNSET
    water_top: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        hand = []
        for hand_item_data in self.hand:
            hand_item = []
            for hand_item_item_data in hand_item_data:
                hand_item_item = hand_item_item_data

                hand_item.append(hand_item_item)

            hand.append(hand_item)

        tank = self.tank

        time_s = self.time_s

        object_: list[list[float]] | None | Unset
        if isinstance(self.object_, Unset):
            object_ = UNSET
        elif isinstance(self.object_, list):
            object_ = []
            for object_type_0_item_data in self.object_:
                object_type_0_item = object_type_0_item_data

                object_.append(object_type_0_item)

        else:
            object_ = self.object_

        object_cog: list[float] | None | Unset
        if isinstance(self.object_cog, Unset):
            object_cog = UNSET
        elif isinstance(self.object_cog, list):
            object_cog = self.object_cog

        else:
            object_cog = self.object_cog

        tips: list[list[float]] | None | Unset
        if isinstance(self.tips, Unset):
            tips = UNSET
        elif isinstance(self.tips, list):
            tips = []
            for tips_type_0_item_data in self.tips:
                tips_type_0_item = tips_type_0_item_data

                tips.append(tips_type_0_item)

        else:
            tips = self.tips

        water_top: float | None | Unset
        if isinstance(self.water_top, Unset):
            water_top = UNSET
        else:
            water_top = self.water_top

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "hand": hand,
                "tank": tank,
                "time_s": time_s,
            }
        )
        if object_ is not UNSET:
            field_dict["object"] = object_
        if object_cog is not UNSET:
            field_dict["object_cog"] = object_cog
        if tips is not UNSET:
            field_dict["tips"] = tips
        if water_top is not UNSET:
            field_dict["water_top"] = water_top

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        hand = []
        _hand = d.pop("hand")
        for hand_item_data in _hand:
            hand_item = []
            _hand_item = hand_item_data
            for hand_item_item_data in _hand_item:
                hand_item_item = cast(list[float], hand_item_item_data)

                hand_item.append(hand_item_item)

            hand.append(hand_item)

        tank = cast(list[float], d.pop("tank"))

        time_s = d.pop("time_s")

        def _parse_object_(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                object_type_0 = []
                _object_type_0 = data
                for object_type_0_item_data in _object_type_0:
                    object_type_0_item = cast(list[float], object_type_0_item_data)

                    object_type_0.append(object_type_0_item)

                return object_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        object_ = _parse_object_(d.pop("object", UNSET))

        def _parse_object_cog(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                object_cog_type_0 = cast(list[float], data)

                return object_cog_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        object_cog = _parse_object_cog(d.pop("object_cog", UNSET))

        def _parse_tips(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                tips_type_0 = []
                _tips_type_0 = data
                for tips_type_0_item_data in _tips_type_0:
                    tips_type_0_item = cast(list[float], tips_type_0_item_data)

                    tips_type_0.append(tips_type_0_item)

                return tips_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        tips = _parse_tips(d.pop("tips", UNSET))

        def _parse_water_top(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        water_top = _parse_water_top(d.pop("water_top", UNSET))

        scene_outline = cls(
            hand=hand,
            tank=tank,
            time_s=time_s,
            object_=object_,
            object_cog=object_cog,
            tips=tips,
            water_top=water_top,
        )

        scene_outline.additional_properties = d
        return scene_outline

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
