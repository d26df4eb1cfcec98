from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.pose_3d_sample import Pose3DSample


T = TypeVar("T", bound="FreeBody3DReport")


@_attrs_define
class FreeBody3DReport:
    """What a free object did over a 3D run (since 0.4.16).

    Attributes:
        angular_velocity_rad_s (list[float]):
        center (list[float]): The centre of gravity at the end (m) and how far it moved from the start (m).
        density (float): The object's density (kg/m^3) and mass (kg).
        displacement (list[float]):
        mass_kg (float):
        orientation_deg (list[float]): The orientation at the end, as the scene's `object.orientation_deg` (`[roll,
            pitch, yaw]`, degrees, about the fixed x, y and z axes in that order).
        rotation_vector_deg (list[float]): The rotation from the start (axis times angle, degrees, tank's frame).
        track (list[Pose3DSample]): The pose after every step.
        velocity (list[float]): The velocity of the centre of gravity (m/s) and the angular velocity (rad/s, tank's
            frame) at the end.
    """

    angular_velocity_rad_s: list[float]
    center: list[float]
    density: float
    displacement: list[float]
    mass_kg: float
    orientation_deg: list[float]
    rotation_vector_deg: list[float]
    track: list[Pose3DSample]
    velocity: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        angular_velocity_rad_s = self.angular_velocity_rad_s

        center = self.center

        density = self.density

        displacement = self.displacement

        mass_kg = self.mass_kg

        orientation_deg = self.orientation_deg

        rotation_vector_deg = self.rotation_vector_deg

        track = []
        for track_item_data in self.track:
            track_item = track_item_data.to_dict()
            track.append(track_item)

        velocity = self.velocity

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "angular_velocity_rad_s": angular_velocity_rad_s,
                "center": center,
                "density": density,
                "displacement": displacement,
                "mass_kg": mass_kg,
                "orientation_deg": orientation_deg,
                "rotation_vector_deg": rotation_vector_deg,
                "track": track,
                "velocity": velocity,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose_3d_sample import Pose3DSample  # noqa: PLC0415

        d = dict(src_dict)
        angular_velocity_rad_s = cast(list[float], d.pop("angular_velocity_rad_s"))

        center = cast(list[float], d.pop("center"))

        density = d.pop("density")

        displacement = cast(list[float], d.pop("displacement"))

        mass_kg = d.pop("mass_kg")

        orientation_deg = cast(list[float], d.pop("orientation_deg"))

        rotation_vector_deg = cast(list[float], d.pop("rotation_vector_deg"))

        track = []
        _track = d.pop("track")
        for track_item_data in _track:
            track_item = Pose3DSample.from_dict(track_item_data)

            track.append(track_item)

        velocity = cast(list[float], d.pop("velocity"))

        free_body_3d_report = cls(
            angular_velocity_rad_s=angular_velocity_rad_s,
            center=center,
            density=density,
            displacement=displacement,
            mass_kg=mass_kg,
            orientation_deg=orientation_deg,
            rotation_vector_deg=rotation_vector_deg,
            track=track,
            velocity=velocity,
        )

        free_body_3d_report.additional_properties = d
        return free_body_3d_report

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
