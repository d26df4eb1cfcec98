//! The neuro-controller (thesis section 5.1): burn MLPs for the two inverse maps, trained on
//! simulated datasets. Not built yet: the simulator (`sim`) comes first, because every dataset
//! and model stands on its moment. See the open issues.
