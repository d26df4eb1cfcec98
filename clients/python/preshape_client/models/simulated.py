from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.end_reason import EndReason
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.body_velocity import BodyVelocity
    from ..models.deformation import Deformation
    from ..models.diagnostics import Diagnostics
    from ..models.hand_summary import HandSummary
    from ..models.particle_counts import ParticleCounts
    from ..models.pose import Pose
    from ..models.resolution import Resolution
    from ..models.series import Series
    from ..models.simulated_timings import SimulatedTimings
    from ..models.tendency import Tendency


T = TypeVar("T", bound="Simulated")


@_attrs_define
class Simulated:
    """`POST /v1/simulate`: the result (contract section 3), with the picture when one was asked.

    Attributes:
        angular_impulse_z (float): `int M dt` over the whole run (N*m*s/m).
        cell_forces (list[list[float]]):
        cell_moments (list[float]): Per surface cell, same window average, in cell order (thesis table 4.1 for a
            rectangle).
        diagnostics (Diagnostics):
        effects (list[str]): The physical effects that ran.
        end_reason (EndReason): Why a run ended. `contact`: A finger came within one particle spacing of the object
            (thesis step 6).; `max_time`: `duration_s` elapsed without contact.; `object_at_wall`: A free object's outline
            came within one spacing of a tank wall: contact with the tank is not modelled, so the run ends there with what
            it computed so far.; `fingers_met`: The two fingers came within the contact gap of each other before either
            touched the object: the prescribed motion would carry them through each other, so the run ends.; `unstable`:
            (since 0.3.5) The numbers stopped being physical (SPH: the density more than 20% off rest, a collapsed step; the
            grid: speeds far beyond the hand's, a pressure solve that failed; either: a non-finite value): the run ends with
            what it computed up to the last good step, `diagnostics.stable` false and `diagnostics.instability` saying when,
            where and what. Until 0.3.4 such a run was an error and its result was lost.
        force (list[float]): Net force on the object, same window average (N/m).
        moment_z (float): Moment on the object about its centre of gravity, averaged over the last
            `resolution.moment_window_s` (N*m/m, counter-clockwise positive).
        particles (ParticleCounts):
        resolution (Resolution): How the run was discretised.
        series (Series): Time series, one entry per step (thinned evenly to at most 4000 points on long runs).
        sim_time_s (float):
        steps (int):
        tendency (Tendency): Which way the object would go if let free.
        timings (SimulatedTimings): Wall time spent in each stage of the step (s).
        wall_time_s (float):
        contact_time_s (float | None | Unset):
        deformation (Deformation | None | Unset): The largest deformation (only with a `compliance`).
        hand (HandSummary | None | Unset):
        mean_moment_z (float | Unset): The time average of `series.moment_z` over the whole run (N*m/m): the quantity
            the datasets, models and service's proofs mean by "the moment", because it converges with resolution where the
            end-window `moment_z` does not. Default: 0.0.
        picture_png (None | str | Unset): The state at the end, coloured by the `picture` field asked for, as a base64
            PNG.
        pose (None | Pose | Unset): A free object's final pose (only with `object.motion: "free"`).
        velocity (BodyVelocity | None | Unset): A free object's final velocities.
    """

    angular_impulse_z: float
    cell_forces: list[list[float]]
    cell_moments: list[float]
    diagnostics: Diagnostics
    effects: list[str]
    end_reason: EndReason
    force: list[float]
    moment_z: float
    particles: ParticleCounts
    resolution: Resolution
    series: Series
    sim_time_s: float
    steps: int
    tendency: Tendency
    timings: SimulatedTimings
    wall_time_s: float
    contact_time_s: float | None | Unset = UNSET
    deformation: Deformation | None | Unset = UNSET
    hand: HandSummary | None | Unset = UNSET
    mean_moment_z: float | Unset = 0.0
    picture_png: None | str | Unset = UNSET
    pose: None | Pose | Unset = UNSET
    velocity: BodyVelocity | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.body_velocity import BodyVelocity  # noqa: PLC0415
        from ..models.deformation import Deformation  # noqa: PLC0415
        from ..models.hand_summary import HandSummary  # noqa: PLC0415
        from ..models.pose import Pose  # noqa: PLC0415

        angular_impulse_z = self.angular_impulse_z

        cell_forces = []
        for cell_forces_item_data in self.cell_forces:
            cell_forces_item = cell_forces_item_data

            cell_forces.append(cell_forces_item)

        cell_moments = self.cell_moments

        diagnostics = self.diagnostics.to_dict()

        effects = self.effects

        end_reason = self.end_reason.value

        force = self.force

        moment_z = self.moment_z

        particles = self.particles.to_dict()

        resolution = self.resolution.to_dict()

        series = self.series.to_dict()

        sim_time_s = self.sim_time_s

        steps = self.steps

        tendency = self.tendency.to_dict()

        timings = self.timings.to_dict()

        wall_time_s = self.wall_time_s

        contact_time_s: float | None | Unset
        if isinstance(self.contact_time_s, Unset):
            contact_time_s = UNSET
        else:
            contact_time_s = self.contact_time_s

        deformation: dict[str, Any] | None | Unset
        if isinstance(self.deformation, Unset):
            deformation = UNSET
        elif isinstance(self.deformation, Deformation):
            deformation = self.deformation.to_dict()
        else:
            deformation = self.deformation

        hand: dict[str, Any] | None | Unset
        if isinstance(self.hand, Unset):
            hand = UNSET
        elif isinstance(self.hand, HandSummary):
            hand = self.hand.to_dict()
        else:
            hand = self.hand

        mean_moment_z = self.mean_moment_z

        picture_png: None | str | Unset
        if isinstance(self.picture_png, Unset):
            picture_png = UNSET
        else:
            picture_png = self.picture_png

        pose: dict[str, Any] | None | Unset
        if isinstance(self.pose, Unset):
            pose = UNSET
        elif isinstance(self.pose, Pose):
            pose = self.pose.to_dict()
        else:
            pose = self.pose

        velocity: dict[str, Any] | None | Unset
        if isinstance(self.velocity, Unset):
            velocity = UNSET
        elif isinstance(self.velocity, BodyVelocity):
            velocity = self.velocity.to_dict()
        else:
            velocity = self.velocity

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "angular_impulse_z": angular_impulse_z,
                "cell_forces": cell_forces,
                "cell_moments": cell_moments,
                "diagnostics": diagnostics,
                "effects": effects,
                "end_reason": end_reason,
                "force": force,
                "moment_z": moment_z,
                "particles": particles,
                "resolution": resolution,
                "series": series,
                "sim_time_s": sim_time_s,
                "steps": steps,
                "tendency": tendency,
                "timings": timings,
                "wall_time_s": wall_time_s,
            }
        )
        if contact_time_s is not UNSET:
            field_dict["contact_time_s"] = contact_time_s
        if deformation is not UNSET:
            field_dict["deformation"] = deformation
        if hand is not UNSET:
            field_dict["hand"] = hand
        if mean_moment_z is not UNSET:
            field_dict["mean_moment_z"] = mean_moment_z
        if picture_png is not UNSET:
            field_dict["picture_png"] = picture_png
        if pose is not UNSET:
            field_dict["pose"] = pose
        if velocity is not UNSET:
            field_dict["velocity"] = velocity

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.body_velocity import BodyVelocity  # noqa: PLC0415
        from ..models.deformation import Deformation  # noqa: PLC0415
        from ..models.diagnostics import Diagnostics  # noqa: PLC0415
        from ..models.hand_summary import HandSummary  # noqa: PLC0415
        from ..models.particle_counts import ParticleCounts  # noqa: PLC0415
        from ..models.pose import Pose  # noqa: PLC0415
        from ..models.resolution import Resolution  # noqa: PLC0415
        from ..models.series import Series  # noqa: PLC0415
        from ..models.simulated_timings import SimulatedTimings  # noqa: PLC0415
        from ..models.tendency import Tendency  # noqa: PLC0415

        d = dict(src_dict)
        angular_impulse_z = d.pop("angular_impulse_z")

        cell_forces = []
        _cell_forces = d.pop("cell_forces")
        for cell_forces_item_data in _cell_forces:
            cell_forces_item = cast(list[float], cell_forces_item_data)

            cell_forces.append(cell_forces_item)

        cell_moments = cast(list[float], d.pop("cell_moments"))

        diagnostics = Diagnostics.from_dict(d.pop("diagnostics"))

        effects = cast(list[str], d.pop("effects"))

        end_reason = EndReason(d.pop("end_reason"))

        force = cast(list[float], d.pop("force"))

        moment_z = d.pop("moment_z")

        particles = ParticleCounts.from_dict(d.pop("particles"))

        resolution = Resolution.from_dict(d.pop("resolution"))

        series = Series.from_dict(d.pop("series"))

        sim_time_s = d.pop("sim_time_s")

        steps = d.pop("steps")

        tendency = Tendency.from_dict(d.pop("tendency"))

        timings = SimulatedTimings.from_dict(d.pop("timings"))

        wall_time_s = d.pop("wall_time_s")

        def _parse_contact_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        contact_time_s = _parse_contact_time_s(d.pop("contact_time_s", UNSET))

        def _parse_deformation(data: object) -> Deformation | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                deformation_type_0 = Deformation.from_dict(data)

                return deformation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Deformation | None | Unset, data)

        deformation = _parse_deformation(d.pop("deformation", UNSET))

        def _parse_hand(data: object) -> HandSummary | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                hand_type_0 = HandSummary.from_dict(data)

                return hand_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(HandSummary | None | Unset, data)

        hand = _parse_hand(d.pop("hand", UNSET))

        mean_moment_z = d.pop("mean_moment_z", UNSET)

        def _parse_picture_png(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        picture_png = _parse_picture_png(d.pop("picture_png", UNSET))

        def _parse_pose(data: object) -> None | Pose | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                pose_type_0 = Pose.from_dict(data)

                return pose_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Pose | Unset, data)

        pose = _parse_pose(d.pop("pose", UNSET))

        def _parse_velocity(data: object) -> BodyVelocity | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                velocity_type_0 = BodyVelocity.from_dict(data)

                return velocity_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BodyVelocity | None | Unset, data)

        velocity = _parse_velocity(d.pop("velocity", UNSET))

        simulated = cls(
            angular_impulse_z=angular_impulse_z,
            cell_forces=cell_forces,
            cell_moments=cell_moments,
            diagnostics=diagnostics,
            effects=effects,
            end_reason=end_reason,
            force=force,
            moment_z=moment_z,
            particles=particles,
            resolution=resolution,
            series=series,
            sim_time_s=sim_time_s,
            steps=steps,
            tendency=tendency,
            timings=timings,
            wall_time_s=wall_time_s,
            contact_time_s=contact_time_s,
            deformation=deformation,
            hand=hand,
            mean_moment_z=mean_moment_z,
            picture_png=picture_png,
            pose=pose,
            velocity=velocity,
        )

        simulated.additional_properties = d
        return simulated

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
