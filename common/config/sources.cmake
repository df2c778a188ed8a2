target_sources(cartwheel_common PRIVATE ${CMAKE_CURRENT_LIST_DIR}/toml_table.cpp)
