from enum import StrEnum


class Method(StrEnum):
    AUTO = "auto"
    GRID = "grid"
    SPH = "sph"

    def __str__(self) -> str:
        return str(self.value)
