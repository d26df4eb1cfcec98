from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.end_reason import EndReason
from ..models.immersion import Immersion
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.free_body_3d_report import FreeBody3DReport
    from ..models.loads_3d_sample import Loads3DSample
    from ..models.preset_error import PresetError
    from ..models.tendency_3d import Tendency3D


T = TypeVar("T", bound="Simulated3D")


@_attrs_define
class Simulated3D:
    """`POST /v1/simulate` on a 3D scene: its result (contract section 3a), with the speed on two slices through the object
    when `?picture=speed` asked for it.

        Attributes:
            cell_forces (list[list[float]]): Each surface cell's mean force (N) and moment about the centre of gravity (N m)
                over the run, from the surface integral (since 0.4.9; the order of `crate::shape3d::Shape3d::surface_cell`);
                they sum to the `surface_` means. Empty without an object.
            cell_moments (list[list[float]]):
            cells (list[int]): Cells along x, y and z, and their size (m).
            cfl (float):
            dimension (int):
            end_reason (EndReason): Why a run ended. `contact`: A finger came within one particle spacing of the object
                (thesis step 6).; `max_time`: `duration_s` elapsed without contact.; `object_at_wall`: A free object's outline
                came within one spacing of a tank wall: contact with the tank is not modelled, so the run ends there with what
                it computed so far.; `fingers_met`: The two fingers came within the contact gap of each other before either
                touched the object: the prescribed motion would carry them through each other, so the run ends.; `unstable`:
                (since 0.3.5) The numbers stopped being physical (SPH: the density more than 20% off rest, a collapsed step; the
                grid: speeds far beyond the hand's, a pressure solve that failed; either: a non-finite value): the run ends with
                what it computed up to the last good step, `diagnostics.stable` false and `diagnostics.instability` saying when,
                where and what. Until 0.3.4 such a run was an error and its result was lost.
            error_note (str): What `preset_error` covers, or why it is null.
            force (list[float]): The fluid's force (N) and moment about the object's centre of gravity (N m) over the last
                step, from the immersed-boundary forcing.
            grid_shift (list[float]): The shares of a cell by which the grid was shifted under the scene along x, y and z
                (since 0.4.17; zero unless the scene's `numerics.grid_shift` or a placement study set it).
            history (list[Loads3DSample]): The loads step by step.
            immersion (Immersion): How the solids' velocity is blended into the fluid's. `zeroth_order`: `u = V + mu0
                (u_fluid - V)` (Weymouth & Yue 2011).; `first_order`: With the first moment's term `mu1 n . grad (u_fluid - V)`
                (Maertens & Weymouth 2015).
            max_poisson_iterations (int):
            max_volume_error (float): Largest `|div u| dt` after any step.
            mean_force (list[float]): Their time averages over the run.
            mean_moment (list[float]):
            method (str):
            moment (list[float]):
            rejected_steps (int):
            sim_time_s (float):
            spacing (float):
            steps (int):
            surface_mean_force (list[float]): The cross-check (since 0.4.9): the mean force and moment from the surface
                integral of pressure and viscous traction, which the forcing does not use.
            surface_mean_moment (list[float]):
            tendency (Tendency3D): Which way the object tends to move: the mean moment's axis (unit, right-handed: the sense
                of rotation) and the mean force's direction.
            unconverged_solves (int):
            wall_time_s (float):
            free_body (FreeBody3DReport | None | Unset): What a free object did (since 0.4.16; `None` for a held one).
            picture_png (None | str | Unset): The speed at the end on the planes through the object normal to z and to x, a
                base64 PNG.
            preset_error (None | PresetError | Unset): How far this resolution is from converged, as the committed 3D study
                measured it (since 0.4.8; null before): `None` at a cell or CFL number the study did not run.
    """

    cell_forces: list[list[float]]
    cell_moments: list[list[float]]
    cells: list[int]
    cfl: float
    dimension: int
    end_reason: EndReason
    error_note: str
    force: list[float]
    grid_shift: list[float]
    history: list[Loads3DSample]
    immersion: Immersion
    max_poisson_iterations: int
    max_volume_error: float
    mean_force: list[float]
    mean_moment: list[float]
    method: str
    moment: list[float]
    rejected_steps: int
    sim_time_s: float
    spacing: float
    steps: int
    surface_mean_force: list[float]
    surface_mean_moment: list[float]
    tendency: Tendency3D
    unconverged_solves: int
    wall_time_s: float
    free_body: FreeBody3DReport | None | Unset = UNSET
    picture_png: None | str | Unset = UNSET
    preset_error: None | PresetError | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.free_body_3d_report import FreeBody3DReport  # noqa: PLC0415
        from ..models.preset_error import PresetError  # noqa: PLC0415

        cell_forces = []
        for cell_forces_item_data in self.cell_forces:
            cell_forces_item = cell_forces_item_data

            cell_forces.append(cell_forces_item)

        cell_moments = []
        for cell_moments_item_data in self.cell_moments:
            cell_moments_item = cell_moments_item_data

            cell_moments.append(cell_moments_item)

        cells = self.cells

        cfl = self.cfl

        dimension = self.dimension

        end_reason = self.end_reason.value

        error_note = self.error_note

        force = self.force

        grid_shift = self.grid_shift

        history = []
        for history_item_data in self.history:
            history_item = history_item_data.to_dict()
            history.append(history_item)

        immersion = self.immersion.value

        max_poisson_iterations = self.max_poisson_iterations

        max_volume_error = self.max_volume_error

        mean_force = self.mean_force

        mean_moment = self.mean_moment

        method = self.method

        moment = self.moment

        rejected_steps = self.rejected_steps

        sim_time_s = self.sim_time_s

        spacing = self.spacing

        steps = self.steps

        surface_mean_force = self.surface_mean_force

        surface_mean_moment = self.surface_mean_moment

        tendency = self.tendency.to_dict()

        unconverged_solves = self.unconverged_solves

        wall_time_s = self.wall_time_s

        free_body: dict[str, Any] | None | Unset
        if isinstance(self.free_body, Unset):
            free_body = UNSET
        elif isinstance(self.free_body, FreeBody3DReport):
            free_body = self.free_body.to_dict()
        else:
            free_body = self.free_body

        picture_png: None | str | Unset
        if isinstance(self.picture_png, Unset):
            picture_png = UNSET
        else:
            picture_png = self.picture_png

        preset_error: dict[str, Any] | None | Unset
        if isinstance(self.preset_error, Unset):
            preset_error = UNSET
        elif isinstance(self.preset_error, PresetError):
            preset_error = self.preset_error.to_dict()
        else:
            preset_error = self.preset_error

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cell_forces": cell_forces,
                "cell_moments": cell_moments,
                "cells": cells,
                "cfl": cfl,
                "dimension": dimension,
                "end_reason": end_reason,
                "error_note": error_note,
                "force": force,
                "grid_shift": grid_shift,
                "history": history,
                "immersion": immersion,
                "max_poisson_iterations": max_poisson_iterations,
                "max_volume_error": max_volume_error,
                "mean_force": mean_force,
                "mean_moment": mean_moment,
                "method": method,
                "moment": moment,
                "rejected_steps": rejected_steps,
                "sim_time_s": sim_time_s,
                "spacing": spacing,
                "steps": steps,
                "surface_mean_force": surface_mean_force,
                "surface_mean_moment": surface_mean_moment,
                "tendency": tendency,
                "unconverged_solves": unconverged_solves,
                "wall_time_s": wall_time_s,
            }
        )
        if free_body is not UNSET:
            field_dict["free_body"] = free_body
        if picture_png is not UNSET:
            field_dict["picture_png"] = picture_png
        if preset_error is not UNSET:
            field_dict["preset_error"] = preset_error

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.free_body_3d_report import FreeBody3DReport  # noqa: PLC0415
        from ..models.loads_3d_sample import Loads3DSample  # noqa: PLC0415
        from ..models.preset_error import PresetError  # noqa: PLC0415
        from ..models.tendency_3d import Tendency3D  # noqa: PLC0415

        d = dict(src_dict)
        cell_forces = []
        _cell_forces = d.pop("cell_forces")
        for cell_forces_item_data in _cell_forces:
            cell_forces_item = cast(list[float], cell_forces_item_data)

            cell_forces.append(cell_forces_item)

        cell_moments = []
        _cell_moments = d.pop("cell_moments")
        for cell_moments_item_data in _cell_moments:
            cell_moments_item = cast(list[float], cell_moments_item_data)

            cell_moments.append(cell_moments_item)

        cells = cast(list[int], d.pop("cells"))

        cfl = d.pop("cfl")

        dimension = d.pop("dimension")

        end_reason = EndReason(d.pop("end_reason"))

        error_note = d.pop("error_note")

        force = cast(list[float], d.pop("force"))

        grid_shift = cast(list[float], d.pop("grid_shift"))

        history = []
        _history = d.pop("history")
        for history_item_data in _history:
            history_item = Loads3DSample.from_dict(history_item_data)

            history.append(history_item)

        immersion = Immersion(d.pop("immersion"))

        max_poisson_iterations = d.pop("max_poisson_iterations")

        max_volume_error = d.pop("max_volume_error")

        mean_force = cast(list[float], d.pop("mean_force"))

        mean_moment = cast(list[float], d.pop("mean_moment"))

        method = d.pop("method")

        moment = cast(list[float], d.pop("moment"))

        rejected_steps = d.pop("rejected_steps")

        sim_time_s = d.pop("sim_time_s")

        spacing = d.pop("spacing")

        steps = d.pop("steps")

        surface_mean_force = cast(list[float], d.pop("surface_mean_force"))

        surface_mean_moment = cast(list[float], d.pop("surface_mean_moment"))

        tendency = Tendency3D.from_dict(d.pop("tendency"))

        unconverged_solves = d.pop("unconverged_solves")

        wall_time_s = d.pop("wall_time_s")

        def _parse_free_body(data: object) -> FreeBody3DReport | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                free_body_type_0 = FreeBody3DReport.from_dict(data)

                return free_body_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FreeBody3DReport | None | Unset, data)

        free_body = _parse_free_body(d.pop("free_body", UNSET))

        def _parse_picture_png(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        picture_png = _parse_picture_png(d.pop("picture_png", UNSET))

        def _parse_preset_error(data: object) -> None | PresetError | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                preset_error_type_0 = PresetError.from_dict(data)

                return preset_error_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PresetError | Unset, data)

        preset_error = _parse_preset_error(d.pop("preset_error", UNSET))

        simulated_3d = cls(
            cell_forces=cell_forces,
            cell_moments=cell_moments,
            cells=cells,
            cfl=cfl,
            dimension=dimension,
            end_reason=end_reason,
            error_note=error_note,
            force=force,
            grid_shift=grid_shift,
            history=history,
            immersion=immersion,
            max_poisson_iterations=max_poisson_iterations,
            max_volume_error=max_volume_error,
            mean_force=mean_force,
            mean_moment=mean_moment,
            method=method,
            moment=moment,
            rejected_steps=rejected_steps,
            sim_time_s=sim_time_s,
            spacing=spacing,
            steps=steps,
            surface_mean_force=surface_mean_force,
            surface_mean_moment=surface_mean_moment,
            tendency=tendency,
            unconverged_solves=unconverged_solves,
            wall_time_s=wall_time_s,
            free_body=free_body,
            picture_png=picture_png,
            preset_error=preset_error,
        )

        simulated_3d.additional_properties = d
        return simulated_3d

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
