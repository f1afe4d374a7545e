# planning: contact modes, backprojections and (later) the preimage planner (DESIGN §6).
viscon_add_module(planning
  SOURCES motion.cpp contact_modes.cpp backprojection.cpp random_scene.cpp critical_directions.cpp
          planner.cpp planning_problem.cpp candidate_directions.cpp preimage_search.cpp
          segment_pieces.cpp vision_force_preimage.cpp
  PUBLIC_DEPS viscon::geometry viscon::scene viscon::surfaces)
