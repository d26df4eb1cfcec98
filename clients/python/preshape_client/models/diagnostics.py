from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.instability_report import InstabilityReport


T = TypeVar("T", bound="Diagnostics")


@_attrs_define
class Diagnostics:
    """
    Attributes:
        max_density_deviation (float): Largest `|rho - rho0| / rho0` of any fluid particle over the run.
        max_dt (float): Largest time step taken (s).
        max_mach (float): `max_speed / sound_speed`: should stay under 0.1 for weak compressibility.
        max_speed (float): Largest fluid speed over the run (m/s).
        min_dt (float): Smallest time step taken (s).
        moment_window_std (float): Standard deviation of the moment inside the averaging window (N*m/m): how much
            acoustic ringing the window average smooths away.
        reaction_moment_z (float): `moment_z` estimated instead from the particle pair reactions on the object (same
            window): a cross-check of the surface-pressure moment.
        sound_speed (float): Artificial sound speed c0 (m/s).
        stable (bool): True when the density deviation stayed within 3% and the Mach number within 0.2: the weakly
            compressible regime whose pressures can be trusted.
        final_gap (float | None | Unset): Smallest gap between the hand and the object at the end (m); null without
            both.
        instability (InstabilityReport | None | Unset): (since 0.3.5) When the run ended `unstable`: the step, time and
            place where its numbers stopped being physical, and what went wrong. Absent otherwise.
        pressure_mean_moment_z (float | None | Unset): (grid, fixed object; since 0.3.4) The mean over the run of the
            pressure's moment alone, `-int chi (r x grad p) dA` over the object's smoothed inside, without the traction that
            the moment of record (the immersed-boundary forcing) also carries: `mean_moment_z` minus this is the band's
            tangential pull, which on a circle is all of it. Absent for SPH and for a free object.
    """

    max_density_deviation: float
    max_dt: float
    max_mach: float
    max_speed: float
    min_dt: float
    moment_window_std: float
    reaction_moment_z: float
    sound_speed: float
    stable: bool
    final_gap: float | None | Unset = UNSET
    instability: InstabilityReport | None | Unset = UNSET
    pressure_mean_moment_z: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.instability_report import InstabilityReport  # noqa: PLC0415

        max_density_deviation = self.max_density_deviation

        max_dt = self.max_dt

        max_mach = self.max_mach

        max_speed = self.max_speed

        min_dt = self.min_dt

        moment_window_std = self.moment_window_std

        reaction_moment_z = self.reaction_moment_z

        sound_speed = self.sound_speed

        stable = self.stable

        final_gap: float | None | Unset
        if isinstance(self.final_gap, Unset):
            final_gap = UNSET
        else:
            final_gap = self.final_gap

        instability: dict[str, Any] | None | Unset
        if isinstance(self.instability, Unset):
            instability = UNSET
        elif isinstance(self.instability, InstabilityReport):
            instability = self.instability.to_dict()
        else:
            instability = self.instability

        pressure_mean_moment_z: float | None | Unset
        if isinstance(self.pressure_mean_moment_z, Unset):
            pressure_mean_moment_z = UNSET
        else:
            pressure_mean_moment_z = self.pressure_mean_moment_z

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "max_density_deviation": max_density_deviation,
                "max_dt": max_dt,
                "max_mach": max_mach,
                "max_speed": max_speed,
                "min_dt": min_dt,
                "moment_window_std": moment_window_std,
                "reaction_moment_z": reaction_moment_z,
                "sound_speed": sound_speed,
                "stable": stable,
            }
        )
        if final_gap is not UNSET:
            field_dict["final_gap"] = final_gap
        if instability is not UNSET:
            field_dict["instability"] = instability
        if pressure_mean_moment_z is not UNSET:
            field_dict["pressure_mean_moment_z"] = pressure_mean_moment_z

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.instability_report import InstabilityReport  # noqa: PLC0415

        d = dict(src_dict)
        max_density_deviation = d.pop("max_density_deviation")

        max_dt = d.pop("max_dt")

        max_mach = d.pop("max_mach")

        max_speed = d.pop("max_speed")

        min_dt = d.pop("min_dt")

        moment_window_std = d.pop("moment_window_std")

        reaction_moment_z = d.pop("reaction_moment_z")

        sound_speed = d.pop("sound_speed")

        stable = d.pop("stable")

        def _parse_final_gap(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        final_gap = _parse_final_gap(d.pop("final_gap", UNSET))

        def _parse_instability(data: object) -> InstabilityReport | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                instability_type_0 = InstabilityReport.from_dict(data)

                return instability_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(InstabilityReport | None | Unset, data)

        instability = _parse_instability(d.pop("instability", UNSET))

        def _parse_pressure_mean_moment_z(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        pressure_mean_moment_z = _parse_pressure_mean_moment_z(d.pop("pressure_mean_moment_z", UNSET))

        diagnostics = cls(
            max_density_deviation=max_density_deviation,
            max_dt=max_dt,
            max_mach=max_mach,
            max_speed=max_speed,
            min_dt=min_dt,
            moment_window_std=moment_window_std,
            reaction_moment_z=reaction_moment_z,
            sound_speed=sound_speed,
            stable=stable,
            final_gap=final_gap,
            instability=instability,
            pressure_mean_moment_z=pressure_mean_moment_z,
        )

        diagnostics.additional_properties = d
        return diagnostics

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
