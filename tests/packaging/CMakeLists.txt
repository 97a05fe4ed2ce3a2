# Proves the installed tree works: install into a scratch prefix, then configure, build and
# run a tiny downstream project that does find_package(PlaningKit).
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
add_test(NAME packaging.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
set_tests_properties(packaging.install PROPERTIES FIXTURES_SETUP installed_tree LABELS packaging)

add_test(NAME packaging.consumer
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-build
                 -DPREFIX=${prefix}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 "-DSANITIZE_FLAGS=$<$<BOOL:${PLANING_SANITIZE}>:-fsanitize=address,undefined>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_consumer.cmake)
set_tests_properties(packaging.consumer PROPERTIES FIXTURES_REQUIRED installed_tree
                                                   LABELS packaging TIMEOUT 300)
