from enum import StrEnum


class Shape3DKind(StrEnum):
    BOX = "box"
    CYLINDER = "cylinder"
    SPHERE = "sphere"

    def __str__(self) -> str:
        return str(self.value)
