# The board interface every board implements (board.hpp): header only.
add_library(haptos_board_api INTERFACE)
target_include_directories(haptos_board_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haptos_board_api INTERFACE haptos::shared)
