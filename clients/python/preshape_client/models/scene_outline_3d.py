from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.face_3d import Face3D


T = TypeVar("T", bound="SceneOutline3D")


@_attrs_define
class SceneOutline3D:
    """A 3D scene's bodies at one instant as faces to draw (m, tank frame): what `/v1/outline` answers for a 3D scene
    (since 0.4.11), the same polygons as the ParaView file's.

        Attributes:
            dimension (int):
            faces (list[Face3D]): Every face: its corners in order and its body (0 the object, 1 the palm, 2 + k finger k).
            fingers (list[str]): The finger names, in the order of the bodies 2, 3, ..
            tank (list[float]): The tank's width, height and depth (x, y, z; y up).
            time_s (float):
            tips (list[list[float]]): The fingertips, finger by finger.
            object_cog (list[float] | None | Unset): The object's centre of gravity.
    """

    dimension: int
    faces: list[Face3D]
    fingers: list[str]
    tank: list[float]
    time_s: float
    tips: list[list[float]]
    object_cog: list[float] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        dimension = self.dimension

        faces = []
        for faces_item_data in self.faces:
            faces_item = faces_item_data.to_dict()
            faces.append(faces_item)

        fingers = self.fingers

        tank = self.tank

        time_s = self.time_s

        tips = []
        for tips_item_data in self.tips:
            tips_item = tips_item_data

            tips.append(tips_item)

        object_cog: list[float] | None | Unset
        if isinstance(self.object_cog, Unset):
            object_cog = UNSET
        elif isinstance(self.object_cog, list):
            object_cog = self.object_cog

        else:
            object_cog = self.object_cog

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "dimension": dimension,
                "faces": faces,
                "fingers": fingers,
                "tank": tank,
                "time_s": time_s,
                "tips": tips,
            }
        )
        if object_cog is not UNSET:
            field_dict["object_cog"] = object_cog

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.face_3d import Face3D  # noqa: PLC0415

        d = dict(src_dict)
        dimension = d.pop("dimension")

        faces = []
        _faces = d.pop("faces")
        for faces_item_data in _faces:
            faces_item = Face3D.from_dict(faces_item_data)

            faces.append(faces_item)

        fingers = cast(list[str], d.pop("fingers"))

        tank = cast(list[float], d.pop("tank"))

        time_s = d.pop("time_s")

        tips = []
        _tips = d.pop("tips")
        for tips_item_data in _tips:
            tips_item = cast(list[float], tips_item_data)

            tips.append(tips_item)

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

        scene_outline_3d = cls(
            dimension=dimension,
            faces=faces,
            fingers=fingers,
            tank=tank,
            time_s=time_s,
            tips=tips,
            object_cog=object_cog,
        )

        scene_outline_3d.additional_properties = d
        return scene_outline_3d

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
