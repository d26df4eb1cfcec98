"""Contains all the data models used in inputs/outputs"""

from .activated import Activated
from .approach_answer import ApproachAnswer
from .approach_answer_3d import ApproachAnswer3D
from .approach_request import ApproachRequest
from .approach_request_3d import ApproachRequest3D
from .body_velocity import BodyVelocity
from .builtin_hand import BuiltinHand
from .candidate_report import CandidateReport
from .compliance_spec import ComplianceSpec
from .correction_view import CorrectionView
from .deformation import Deformation
from .desired import Desired
from .desired_3d import Desired3D
from .diagnostics import Diagnostics
from .end_reason import EndReason
from .face_3d import Face3D
from .finer_steps import FinerSteps
from .finger_3d_spec import Finger3DSpec
from .finger_answer import FingerAnswer
from .fluid_3d_spec import Fluid3DSpec
from .fluid_spec import FluidSpec
from .free_body_3d_report import FreeBody3DReport
from .generate_job import GenerateJob
from .hand_3d_spec import Hand3DSpec
from .hand_geometry import HandGeometry
from .hand_spec import HandSpec
from .hand_summary import HandSummary
from .health import Health
from .immersion import Immersion
from .instability_report import InstabilityReport
from .job_list import JobList
from .job_state import JobState
from .job_view import JobView
from .kernel_kind import KernelKind
from .loads_3d_sample import Loads3DSample
from .map_kind import MapKind
from .method import Method
from .miss_3d import Miss3D
from .mode import Mode
from .model_info import ModelInfo
from .model_list import ModelList
from .model_view import ModelView
from .motion import Motion
from .motion_3d import Motion3D
from .numerics_3d_spec import Numerics3DSpec
from .numerics_spec import NumericsSpec
from .object_3d_spec import Object3DSpec
from .object_spec import ObjectSpec
from .openapi_response_200 import OpenapiResponse200
from .palm_3d_spec import Palm3DSpec
from .palm_answer import PalmAnswer
from .palm_spec import PalmSpec
from .particle_counts import ParticleCounts
from .picture import Picture
from .pose import Pose
from .pose_3d_sample import Pose3DSample
from .preset import Preset
from .preset_error import PresetError
from .preshape import Preshape
from .preshape_3d_family import Preshape3DFamily
from .preshape_answer import PreshapeAnswer
from .preshape_answer_3d import PreshapeAnswer3D
from .preshape_request import PreshapeRequest
from .preshape_request_3d import PreshapeRequest3D
from .problem import Problem
from .progress import Progress
from .proof_3d_view import Proof3DView
from .readiness import Readiness
from .refine_report import RefineReport
from .resolution import Resolution
from .rotation import Rotation
from .scene_3d_spec import Scene3DSpec
from .scene_outline import SceneOutline
from .scene_outline_3d import SceneOutline3D
from .scene_spec import SceneSpec
from .search_3d_report import Search3DReport
from .search_report import SearchReport
from .series import Series
from .shape_3d_kind import Shape3DKind
from .shape_kind import ShapeKind
from .simulated import Simulated
from .simulated_3d import Simulated3D
from .simulated_timings import SimulatedTimings
from .tank_3d_spec import Tank3DSpec
from .tank_spec import TankSpec
from .tendency import Tendency
from .tendency_3d import Tendency3D
from .test_metrics import TestMetrics
from .test_metrics_r2 import TestMetricsR2
from .test_metrics_rmse import TestMetricsRmse
from .train_job import TrainJob
from .validation import Validation
from .validation_3d import Validation3D

__all__ = (
    "Activated",
    "ApproachAnswer",
    "ApproachAnswer3D",
    "ApproachRequest",
    "ApproachRequest3D",
    "BodyVelocity",
    "BuiltinHand",
    "CandidateReport",
    "ComplianceSpec",
    "CorrectionView",
    "Deformation",
    "Desired",
    "Desired3D",
    "Diagnostics",
    "EndReason",
    "Face3D",
    "FinerSteps",
    "Finger3DSpec",
    "FingerAnswer",
    "Fluid3DSpec",
    "FluidSpec",
    "FreeBody3DReport",
    "GenerateJob",
    "Hand3DSpec",
    "HandGeometry",
    "HandSpec",
    "HandSummary",
    "Health",
    "Immersion",
    "InstabilityReport",
    "JobList",
    "JobState",
    "JobView",
    "KernelKind",
    "Loads3DSample",
    "MapKind",
    "Method",
    "Miss3D",
    "Mode",
    "ModelInfo",
    "ModelList",
    "ModelView",
    "Motion",
    "Motion3D",
    "Numerics3DSpec",
    "NumericsSpec",
    "Object3DSpec",
    "ObjectSpec",
    "OpenapiResponse200",
    "Palm3DSpec",
    "PalmAnswer",
    "PalmSpec",
    "ParticleCounts",
    "Picture",
    "Pose",
    "Pose3DSample",
    "Preset",
    "PresetError",
    "Preshape",
    "Preshape3DFamily",
    "PreshapeAnswer",
    "PreshapeAnswer3D",
    "PreshapeRequest",
    "PreshapeRequest3D",
    "Problem",
    "Progress",
    "Proof3DView",
    "Readiness",
    "RefineReport",
    "Resolution",
    "Rotation",
    "Scene3DSpec",
    "SceneOutline",
    "SceneOutline3D",
    "SceneSpec",
    "Search3DReport",
    "SearchReport",
    "Series",
    "Shape3DKind",
    "ShapeKind",
    "Simulated",
    "Simulated3D",
    "SimulatedTimings",
    "Tank3DSpec",
    "TankSpec",
    "Tendency",
    "Tendency3D",
    "TestMetrics",
    "TestMetricsR2",
    "TestMetricsRmse",
    "TrainJob",
    "Validation",
    "Validation3D",
)
