from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.kernel_kind import KernelKind
from ..models.method import Method
from ..types import UNSET, Unset

T = TypeVar("T", bound="NumericsSpec")


@_attrs_define
class NumericsSpec:
    """Numerical settings; every one has a physically chosen default.

    Attributes:
        artificial_viscosity (float | Unset): Monaghan artificial viscosity alpha, default 0.02. Default: 0.02.
        background_pressure (float | None | Unset): Background pressure (Pa) that keeps the absolute pressure positive;
            default `null` = `rho0 (5 v_body)^2` with `v_body` the largest hand speed.
        cfl (float | None | Unset): CFL safety factor of the time step; default `null` = the method's
            (`Method::default_cfl`: 0.25 for SPH on `h / (c0 + v_max)` and `sqrt(h / a_max)`, 0.5 for the grid on `dx /
            v_max`), whether or not a preset sets the spacing. A checked scene always holds the value that runs.
        contact_gap_m (float | Unset): The run ends at contact: when a finger's surface comes within this gap of the
            object (m), default `DEFAULT_CONTACT_GAP_M` for every method and resolution. A scene whose fingers start this
            close is refused.
        density_diffusion (float | Unset): delta-SPH density diffusion coefficient (Molteni & Colagrossi 2009), default
            0.1. Default: 0.1.
        eos_exponent (float | Unset): Tait exponent gamma, default 7. Default: 7.0.
        kernel (KernelKind | Unset): Which kernel function a run uses. `wendland_c2`: Wendland C2, `W = 7/(4 pi h^2) (1
            - q/2)^4 (1 + 2q)` (Wendland 1995; Dehnen & Aly 2012).; `cubic_spline`: The M4 cubic spline, `sigma = 10/(7 pi
            h^2)` (Monaghan & Lattanzio 1985).; `gaussian`: The thesis's Gaussian `e^{-q^2}` cut at `q = 2` (eq. 6.7). Here
            it is shifted by its value at the cut so that it reaches zero continuously, and renormalised to integrate to
            one.
        method (Method | Unset): The fluid method of a run (`numerics.method`).

            A scene that names none asks for `auto` (since 0.4.0; until 0.3.6 it ran SPH): the grid unless it needs what
            only SPH carries (`SceneSpec::resolved_method`). A checked scene, a result, a dataset and a model always name
            `sph` or `grid`. `Default` is `Sph`, what a dataset manifest or a checkpoint that names no method was made with
            (before the grid). `sph`: Weakly compressible SPH, fingers and object as "solidified fluid" particles.; `grid`:
            Incompressible Navier-Stokes on a staggered grid with the solids immersed (BDIM).; `auto`: The scene's default:
            the grid unless the scene has a free surface, a compliant object or flexible fingers (or fingers thinner than
            two of the grid's cells), which SPH.
        moment_window_s (float | Unset): Window at the end of the run over which `moment_z`, `force` and `cell_moments`
            are averaged (s), default 0.05. Default: 0.05.
        particle_shifting (bool | Unset): Particle shifting (Sun et al. 2017) keeps particles evenly spread, default
            true. Default: True.
        smoothing_ratio (float | Unset): Smoothing length over spacing, `h / dx`, default 1.3. Default: 1.3.
        sound_speed (float | None | Unset): Artificial sound speed c0 (m/s); default `null` = `sound_speed_factor` times
            the largest speed the hand's kinematics reach, and at least ten times each speed that gravity or a body force
            gives the water or a free object (docs/scenes.md), never below 1 m/s.
        sound_speed_factor (float | Unset): c0 over the largest body speed, default 100. Water squeezed out between
            closing fingers and the object moves up to about ten times as fast as the fingers (measured: 1.3 m/s jets for
            0.1 m/s fingertips in the example), and c0 must stay ten times above that. Default: 100.0.
    """

    artificial_viscosity: float | Unset = 0.02
    background_pressure: float | None | Unset = UNSET
    cfl: float | None | Unset = UNSET
    contact_gap_m: float | Unset = UNSET
    density_diffusion: float | Unset = 0.1
    eos_exponent: float | Unset = 7.0
    kernel: KernelKind | Unset = UNSET
    method: Method | Unset = UNSET
    moment_window_s: float | Unset = 0.05
    particle_shifting: bool | Unset = True
    smoothing_ratio: float | Unset = 1.3
    sound_speed: float | None | Unset = UNSET
    sound_speed_factor: float | Unset = 100.0

    def to_dict(self) -> dict[str, Any]:
        artificial_viscosity = self.artificial_viscosity

        background_pressure: float | None | Unset
        if isinstance(self.background_pressure, Unset):
            background_pressure = UNSET
        else:
            background_pressure = self.background_pressure

        cfl: float | None | Unset
        if isinstance(self.cfl, Unset):
            cfl = UNSET
        else:
            cfl = self.cfl

        contact_gap_m = self.contact_gap_m

        density_diffusion = self.density_diffusion

        eos_exponent = self.eos_exponent

        kernel: str | Unset = UNSET
        if not isinstance(self.kernel, Unset):
            kernel = self.kernel.value

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method.value

        moment_window_s = self.moment_window_s

        particle_shifting = self.particle_shifting

        smoothing_ratio = self.smoothing_ratio

        sound_speed: float | None | Unset
        if isinstance(self.sound_speed, Unset):
            sound_speed = UNSET
        else:
            sound_speed = self.sound_speed

        sound_speed_factor = self.sound_speed_factor

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if artificial_viscosity is not UNSET:
            field_dict["artificial_viscosity"] = artificial_viscosity
        if background_pressure is not UNSET:
            field_dict["background_pressure"] = background_pressure
        if cfl is not UNSET:
            field_dict["cfl"] = cfl
        if contact_gap_m is not UNSET:
            field_dict["contact_gap_m"] = contact_gap_m
        if density_diffusion is not UNSET:
            field_dict["density_diffusion"] = density_diffusion
        if eos_exponent is not UNSET:
            field_dict["eos_exponent"] = eos_exponent
        if kernel is not UNSET:
            field_dict["kernel"] = kernel
        if method is not UNSET:
            field_dict["method"] = method
        if moment_window_s is not UNSET:
            field_dict["moment_window_s"] = moment_window_s
        if particle_shifting is not UNSET:
            field_dict["particle_shifting"] = particle_shifting
        if smoothing_ratio is not UNSET:
            field_dict["smoothing_ratio"] = smoothing_ratio
        if sound_speed is not UNSET:
            field_dict["sound_speed"] = sound_speed
        if sound_speed_factor is not UNSET:
            field_dict["sound_speed_factor"] = sound_speed_factor

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        artificial_viscosity = d.pop("artificial_viscosity", UNSET)

        def _parse_background_pressure(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        background_pressure = _parse_background_pressure(d.pop("background_pressure", UNSET))

        def _parse_cfl(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        cfl = _parse_cfl(d.pop("cfl", UNSET))

        contact_gap_m = d.pop("contact_gap_m", UNSET)

        density_diffusion = d.pop("density_diffusion", UNSET)

        eos_exponent = d.pop("eos_exponent", UNSET)

        _kernel = d.pop("kernel", UNSET)
        kernel: KernelKind | Unset
        if isinstance(_kernel, Unset):
            kernel = UNSET
        else:
            kernel = KernelKind(_kernel)

        _method = d.pop("method", UNSET)
        method: Method | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = Method(_method)

        moment_window_s = d.pop("moment_window_s", UNSET)

        particle_shifting = d.pop("particle_shifting", UNSET)

        smoothing_ratio = d.pop("smoothing_ratio", UNSET)

        def _parse_sound_speed(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sound_speed = _parse_sound_speed(d.pop("sound_speed", UNSET))

        sound_speed_factor = d.pop("sound_speed_factor", UNSET)

        numerics_spec = cls(
            artificial_viscosity=artificial_viscosity,
            background_pressure=background_pressure,
            cfl=cfl,
            contact_gap_m=contact_gap_m,
            density_diffusion=density_diffusion,
            eos_exponent=eos_exponent,
            kernel=kernel,
            method=method,
            moment_window_s=moment_window_s,
            particle_shifting=particle_shifting,
            smoothing_ratio=smoothing_ratio,
            sound_speed=sound_speed,
            sound_speed_factor=sound_speed_factor,
        )

        return numerics_spec
