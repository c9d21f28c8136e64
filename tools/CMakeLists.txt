# rigd-schema: the JSON Schemas of the YAML files, from the Reader's declarations, and the CI
# checks that the committed ones are current and that every shipped YAML validates.
add_executable(rigd-schema rigd_schema.cpp schema_explorer.cpp)
target_link_libraries(rigd-schema PRIVATE rig_app rig_warnings)
target_compile_definitions(rigd-schema PRIVATE RIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(RIG_BUILD_TESTS)
  set(RIG_SCHEMA_PYTHON /usr/bin/python3 CACHE FILEPATH "python3 with jsonschema and yaml")
  add_test(NAME Schema.CommittedSchemasAreCurrent
           COMMAND rigd-schema --check ${PROJECT_SOURCE_DIR}/config)
  add_test(NAME Schema.EveryShippedYamlValidates
           COMMAND ${RIG_SCHEMA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME Schema.MisspeltKeyAndOutOfRangeNumberAreRejected
           COMMAND ${RIG_SCHEMA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py
                   ${PROJECT_SOURCE_DIR} --negative)
  set_tests_properties(Schema.CommittedSchemasAreCurrent Schema.EveryShippedYamlValidates
                       Schema.MisspeltKeyAndOutOfRangeNumberAreRejected PROPERTIES LABELS schema)
endif()
