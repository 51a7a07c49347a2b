# Records (issue 7): the same suites on SQLite (unit) and on a live PostgreSQL server that the
# fixture below starts in the build tree (integration; fails in CI when it cannot start).
set(PEDIS_PG_DIR ${CMAKE_CURRENT_BINARY_DIR}/postgres)
add_test(NAME records_postgres_start
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/records/postgres_fixture.sh start ${PEDIS_PG_DIR})
add_test(NAME records_postgres_stop
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/records/postgres_fixture.sh stop ${PEDIS_PG_DIR})
set_tests_properties(records_postgres_start PROPERTIES FIXTURES_SETUP pedis_postgres LABELS integration TIMEOUT 120)
set_tests_properties(records_postgres_stop PROPERTIES FIXTURES_CLEANUP pedis_postgres LABELS integration TIMEOUT 120)

add_executable(pedis_crash_helper records/crash_helper.cpp)
target_link_libraries(pedis_crash_helper PRIVATE pedis_records pedis_core)

# pedis_records_suite(NAME SOURCES... ): NAME on SQLite and NAME_postgres on PostgreSQL.
function(pedis_records_suite name)
  pedis_add_test(${name} SOURCES ${ARGN} LIBS pedis_pipeline pedis_records LABEL unit)
  target_compile_definitions(${name} PRIVATE PEDIS_CRASH_HELPER="$<TARGET_FILE:pedis_crash_helper>")
  add_dependencies(${name} pedis-cli pedis_crash_helper)
  set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "PEDIS_TEST_BACKEND=sqlite")
  add_test(NAME ${name}_postgres COMMAND ${name})
  get_test_property(${name} ENVIRONMENT _env)
  list(FILTER _env EXCLUDE REGEX "^PEDIS_TEST_BACKEND=")
  set_tests_properties(${name}_postgres PROPERTIES LABELS integration TIMEOUT 300
    FIXTURES_REQUIRED pedis_postgres SKIP_REGULAR_EXPRESSION "PostgreSQL tests skipped"
    ENVIRONMENT "${_env};PEDIS_TEST_BACKEND=postgres;PEDIS_TEST_PG_DIR=${PEDIS_PG_DIR}")
endfunction()

pedis_records_suite(test_records records/test_records.cpp)
pedis_records_suite(test_crash_safety records/test_crash_safety.cpp)
