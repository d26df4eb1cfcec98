from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.motion import Motion
from ..models.shape_kind import ShapeKind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.compliance_spec import ComplianceSpec


T = TypeVar("T", bound="ObjectSpec")


@_attrs_define
class ObjectSpec:
    """The object. Which size fields apply depends on `shape`; a field of another shape is an error.

    Attributes:
        angle_deg (float | Unset): Object frame rotation (degrees, counter-clockwise), default 0. Default: 0.0.
        cells (int | None | Unset): Circle surface cells, default 16 (section 4.3.6).
        cells_per_edge (int | None | Unset): Polygon surface cells per edge, default 4.
        cells_per_face (int | None | Unset): Rectangle surface cells per face, default 4 (thesis table 4.1).
        center (list[float] | Unset): Where the object frame's origin is (m), default (0.5, 0.4).
        compliance (ComplianceSpec | None | Unset): Deformable surface (only for a `fixed` object); default none
            (rigid).
        density (float | None | Unset): Object density (kg/m^3); default the fluid's.
        height (float | None | Unset): Rectangle height (m), default 0.2.
        motion (Motion | Unset): How the object moves. `fixed`: Held in place; the moment on it is measured (default).;
            `free`: Turns and drifts under the fluid's force (eqs. 4.9-4.11).
        radius (float | None | Unset): Circle radius (m), default 0.1.
        shape (ShapeKind | Unset): The object's outline family.
        vertices (list[list[float]] | None | Unset): Polygon vertices in the object frame (m), counter-clockwise;
            required for a polygon.
        width (float | None | Unset): Rectangle width (m), default 0.2.
    """

    angle_deg: float | Unset = 0.0
    cells: int | None | Unset = UNSET
    cells_per_edge: int | None | Unset = UNSET
    cells_per_face: int | None | Unset = UNSET
    center: list[float] | Unset = UNSET
    compliance: ComplianceSpec | None | Unset = UNSET
    density: float | None | Unset = UNSET
    height: float | None | Unset = UNSET
    motion: Motion | Unset = UNSET
    radius: float | None | Unset = UNSET
    shape: ShapeKind | Unset = UNSET
    vertices: list[list[float]] | None | Unset = UNSET
    width: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.compliance_spec import ComplianceSpec  # noqa: PLC0415

        angle_deg = self.angle_deg

        cells: int | None | Unset
        if isinstance(self.cells, Unset):
            cells = UNSET
        else:
            cells = self.cells

        cells_per_edge: int | None | Unset
        if isinstance(self.cells_per_edge, Unset):
            cells_per_edge = UNSET
        else:
            cells_per_edge = self.cells_per_edge

        cells_per_face: int | None | Unset
        if isinstance(self.cells_per_face, Unset):
            cells_per_face = UNSET
        else:
            cells_per_face = self.cells_per_face

        center: list[float] | Unset = UNSET
        if not isinstance(self.center, Unset):
            center = self.center

        compliance: dict[str, Any] | None | Unset
        if isinstance(self.compliance, Unset):
            compliance = UNSET
        elif isinstance(self.compliance, ComplianceSpec):
            compliance = self.compliance.to_dict()
        else:
            compliance = self.compliance

        density: float | None | Unset
        if isinstance(self.density, Unset):
            density = UNSET
        else:
            density = self.density

        height: float | None | Unset
        if isinstance(self.height, Unset):
            height = UNSET
        else:
            height = self.height

        motion: str | Unset = UNSET
        if not isinstance(self.motion, Unset):
            motion = self.motion.value

        radius: float | None | Unset
        if isinstance(self.radius, Unset):
            radius = UNSET
        else:
            radius = self.radius

        shape: str | Unset = UNSET
        if not isinstance(self.shape, Unset):
            shape = self.shape.value

        vertices: list[list[float]] | None | Unset
        if isinstance(self.vertices, Unset):
            vertices = UNSET
        elif isinstance(self.vertices, list):
            vertices = []
            for vertices_type_0_item_data in self.vertices:
                vertices_type_0_item = vertices_type_0_item_data

                vertices.append(vertices_type_0_item)

        else:
            vertices = self.vertices

        width: float | None | Unset
        if isinstance(self.width, Unset):
            width = UNSET
        else:
            width = self.width

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if angle_deg is not UNSET:
            field_dict["angle_deg"] = angle_deg
        if cells is not UNSET:
            field_dict["cells"] = cells
        if cells_per_edge is not UNSET:
            field_dict["cells_per_edge"] = cells_per_edge
        if cells_per_face is not UNSET:
            field_dict["cells_per_face"] = cells_per_face
        if center is not UNSET:
            field_dict["center"] = center
        if compliance is not UNSET:
            field_dict["compliance"] = compliance
        if density is not UNSET:
            field_dict["density"] = density
        if height is not UNSET:
            field_dict["height"] = height
        if motion is not UNSET:
            field_dict["motion"] = motion
        if radius is not UNSET:
            field_dict["radius"] = radius
        if shape is not UNSET:
            field_dict["shape"] = shape
        if vertices is not UNSET:
            field_dict["vertices"] = vertices
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.compliance_spec import ComplianceSpec  # noqa: PLC0415

        d = dict(src_dict)
        angle_deg = d.pop("angle_deg", UNSET)

        def _parse_cells(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        cells = _parse_cells(d.pop("cells", UNSET))

        def _parse_cells_per_edge(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        cells_per_edge = _parse_cells_per_edge(d.pop("cells_per_edge", UNSET))

        def _parse_cells_per_face(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        cells_per_face = _parse_cells_per_face(d.pop("cells_per_face", UNSET))

        center = cast(list[float], d.pop("center", UNSET))

        def _parse_compliance(data: object) -> ComplianceSpec | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                compliance_type_0 = ComplianceSpec.from_dict(data)

                return compliance_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ComplianceSpec | None | Unset, data)

        compliance = _parse_compliance(d.pop("compliance", UNSET))

        def _parse_density(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        density = _parse_density(d.pop("density", UNSET))

        def _parse_height(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        height = _parse_height(d.pop("height", UNSET))

        _motion = d.pop("motion", UNSET)
        motion: Motion | Unset
        if isinstance(_motion, Unset):
            motion = UNSET
        else:
            motion = Motion(_motion)

        def _parse_radius(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        radius = _parse_radius(d.pop("radius", UNSET))

        _shape = d.pop("shape", UNSET)
        shape: ShapeKind | Unset
        if isinstance(_shape, Unset):
            shape = UNSET
        else:
            shape = ShapeKind(_shape)

        def _parse_vertices(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                vertices_type_0 = []
                _vertices_type_0 = data
                for vertices_type_0_item_data in _vertices_type_0:
                    vertices_type_0_item = cast(list[float], vertices_type_0_item_data)

                    vertices_type_0.append(vertices_type_0_item)

                return vertices_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        vertices = _parse_vertices(d.pop("vertices", UNSET))

        def _parse_width(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        width = _parse_width(d.pop("width", UNSET))

        object_spec = cls(
            angle_deg=angle_deg,
            cells=cells,
            cells_per_edge=cells_per_edge,
            cells_per_face=cells_per_face,
            center=center,
            compliance=compliance,
            density=density,
            height=height,
            motion=motion,
            radius=radius,
            shape=shape,
            vertices=vertices,
            width=width,
        )

        return object_spec
