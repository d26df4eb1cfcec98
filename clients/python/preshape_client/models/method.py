from enum import StrEnum


class Method(StrEnum):
    GRID = "grid"
    SPH = "sph"

    def __str__(self) -> str:
        return str(self.value)
