# vision: extraction of P̂'s marker and of feature edges from rendered RGB frames, and PNG
# frames with the extractions drawn on them (DESIGN §5). OpenCV stays private to the two
# .cpp files.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
viscon_add_module(vision
  SOURCES feature_extraction.cpp frame_overlay.cpp
  PUBLIC_DEPS viscon::common
  PRIVATE_DEPS ${OpenCV_LIBS})
target_include_directories(viscon_vision SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
