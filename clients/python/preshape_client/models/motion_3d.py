from enum import StrEnum


class Motion3D(StrEnum):
    FIXED = "fixed"
    FREE = "free"

    def __str__(self) -> str:
        return str(self.value)
