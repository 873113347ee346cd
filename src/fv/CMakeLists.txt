# Finite-volume discretisation: fields, boundary conditions, schemes, fvm/fvc operators.
file(GLOB fv_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
vtank_add_layer(fv SOURCES ${fv_sources} DEPENDS mesh linalg)
