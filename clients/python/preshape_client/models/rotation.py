from enum import StrEnum


class Rotation(StrEnum):
    CLOCKWISE = "clockwise"
    COUNTERCLOCKWISE = "counterclockwise"
    NONE = "none"

    def __str__(self) -> str:
        return str(self.value)
