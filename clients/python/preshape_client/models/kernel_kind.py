from enum import StrEnum


class KernelKind(StrEnum):
    CUBIC_SPLINE = "cubic_spline"
    GAUSSIAN = "gaussian"
    WENDLAND_C2 = "wendland_c2"

    def __str__(self) -> str:
        return str(self.value)
