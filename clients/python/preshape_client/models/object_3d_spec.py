from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.motion_3d import Motion3D
from ..models.shape_3d_kind import Shape3DKind
from ..types import UNSET, Unset

T = TypeVar("T", bound="Object3DSpec")


@_attrs_define
class Object3DSpec:
    """The object (default: the 0.2 m cube in the middle of the default tank).

    Attributes:
        cells_per_edge (int | Unset): Surface cells along each edge of each face of a box, for the per-cell moments (the
            3D thesis table 4.1), default 4. Default: 4.
        center (list[float] | Unset): Centre (m), default the tank's middle of the default tank, [0.3, 0.3, 0.3].
        density (float | None | Unset): A free object's density (kg/m^3), default the water's; only with `motion: free`.
        length (float | None | Unset): A cylinder's length along its own z (m); only for a cylinder.
        motion (Motion3D | Unset): Whether the object is held in place or moves with the water's push. `fixed`: Held:
            the loads on it are measured (the datasets' case).; `free`: A 6-DOF rigid body of `density`.
        orientation_deg (list[float] | Unset): `[roll, pitch, yaw]` (degrees), default [0, 0, 0].
        radius (float | None | Unset): A sphere's or a cylinder's radius (m); only for those.
        shape (Shape3DKind | Unset): The object's shape. `box`: Edges `size` along its own x, y and z.; `sphere`:
            `radius`.; `cylinder`: `radius` and `length` along its own z axis.
        size (list[float] | None | Unset): A box's edges along its own x, y, z (m), default [0.2, 0.2, 0.2]; only for a
            box.
    """

    cells_per_edge: int | Unset = 4
    center: list[float] | Unset = UNSET
    density: float | None | Unset = UNSET
    length: float | None | Unset = UNSET
    motion: Motion3D | Unset = UNSET
    orientation_deg: list[float] | Unset = UNSET
    radius: float | None | Unset = UNSET
    shape: Shape3DKind | Unset = UNSET
    size: list[float] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        cells_per_edge = self.cells_per_edge

        center: list[float] | Unset = UNSET
        if not isinstance(self.center, Unset):
            center = self.center

        density: float | None | Unset
        if isinstance(self.density, Unset):
            density = UNSET
        else:
            density = self.density

        length: float | None | Unset
        if isinstance(self.length, Unset):
            length = UNSET
        else:
            length = self.length

        motion: str | Unset = UNSET
        if not isinstance(self.motion, Unset):
            motion = self.motion.value

        orientation_deg: list[float] | Unset = UNSET
        if not isinstance(self.orientation_deg, Unset):
            orientation_deg = self.orientation_deg

        radius: float | None | Unset
        if isinstance(self.radius, Unset):
            radius = UNSET
        else:
            radius = self.radius

        shape: str | Unset = UNSET
        if not isinstance(self.shape, Unset):
            shape = self.shape.value

        size: list[float] | None | Unset
        if isinstance(self.size, Unset):
            size = UNSET
        elif isinstance(self.size, list):
            size = self.size

        else:
            size = self.size

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if cells_per_edge is not UNSET:
            field_dict["cells_per_edge"] = cells_per_edge
        if center is not UNSET:
            field_dict["center"] = center
        if density is not UNSET:
            field_dict["density"] = density
        if length is not UNSET:
            field_dict["length"] = length
        if motion is not UNSET:
            field_dict["motion"] = motion
        if orientation_deg is not UNSET:
            field_dict["orientation_deg"] = orientation_deg
        if radius is not UNSET:
            field_dict["radius"] = radius
        if shape is not UNSET:
            field_dict["shape"] = shape
        if size is not UNSET:
            field_dict["size"] = size

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cells_per_edge = d.pop("cells_per_edge", UNSET)

        center = cast(list[float], d.pop("center", UNSET))

        def _parse_density(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        density = _parse_density(d.pop("density", UNSET))

        def _parse_length(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        length = _parse_length(d.pop("length", UNSET))

        _motion = d.pop("motion", UNSET)
        motion: Motion3D | Unset
        if isinstance(_motion, Unset):
            motion = UNSET
        else:
            motion = Motion3D(_motion)

        orientation_deg = cast(list[float], d.pop("orientation_deg", UNSET))

        def _parse_radius(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        radius = _parse_radius(d.pop("radius", UNSET))

        _shape = d.pop("shape", UNSET)
        shape: Shape3DKind | Unset
        if isinstance(_shape, Unset):
            shape = UNSET
        else:
            shape = Shape3DKind(_shape)

        def _parse_size(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                size_type_0 = cast(list[float], data)

                return size_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        size = _parse_size(d.pop("size", UNSET))

        object_3d_spec = cls(
            cells_per_edge=cells_per_edge,
            center=center,
            density=density,
            length=length,
            motion=motion,
            orientation_deg=orientation_deg,
            radius=radius,
            shape=shape,
            size=size,
        )

        return object_3d_spec
