from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="Tendency3D")


@_attrs_define
class Tendency3D:
    """Which way the object tends to move: the mean moment's axis (unit, right-handed: the sense of rotation) and the mean
    force's direction.

        Attributes:
            rotation_axis (list[float] | None | Unset):
            translation (list[float] | None | Unset):
    """

    rotation_axis: list[float] | None | Unset = UNSET
    translation: list[float] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        rotation_axis: list[float] | None | Unset
        if isinstance(self.rotation_axis, Unset):
            rotation_axis = UNSET
        elif isinstance(self.rotation_axis, list):
            rotation_axis = self.rotation_axis

        else:
            rotation_axis = self.rotation_axis

        translation: list[float] | None | Unset
        if isinstance(self.translation, Unset):
            translation = UNSET
        elif isinstance(self.translation, list):
            translation = self.translation

        else:
            translation = self.translation

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({})
        if rotation_axis is not UNSET:
            field_dict["rotation_axis"] = rotation_axis
        if translation is not UNSET:
            field_dict["translation"] = translation

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_rotation_axis(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                rotation_axis_type_0 = cast(list[float], data)

                return rotation_axis_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        rotation_axis = _parse_rotation_axis(d.pop("rotation_axis", UNSET))

        def _parse_translation(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                translation_type_0 = cast(list[float], data)

                return translation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        translation = _parse_translation(d.pop("translation", UNSET))

        tendency_3d = cls(
            rotation_axis=rotation_axis,
            translation=translation,
        )

        tendency_3d.additional_properties = d
        return tendency_3d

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
