from enum import StrEnum


class Picture(StrEnum):
    PRESSURE = "pressure"
    SPEED = "speed"

    def __str__(self) -> str:
        return str(self.value)
