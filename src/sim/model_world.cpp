// The model world: event-driven generalized-damper kinematics (in progress).
