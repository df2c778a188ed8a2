# cartwheel_stage(NAME stage SOURCES ... [LIBS ...]): a stage folder's library
# cartwheel_<stage> (alias cartwheel::<stage>, what tests link; it links cartwheel::common and
# LIBS) and its thin executable <stage> built from main.cpp.
function(cartwheel_stage)
  cmake_parse_arguments(S "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_library(cartwheel_${S_NAME} STATIC ${S_SOURCES})
  add_library(cartwheel::${S_NAME} ALIAS cartwheel_${S_NAME})
  target_include_directories(cartwheel_${S_NAME} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(cartwheel_${S_NAME} PUBLIC cartwheel::common ${S_LIBS})
  cartwheel_target_defaults(cartwheel_${S_NAME})

  add_executable(${S_NAME} main.cpp)
  target_link_libraries(${S_NAME} PRIVATE cartwheel::${S_NAME} CLI11::CLI11)
  cartwheel_target_defaults(${S_NAME})
endfunction()
