# Unit tests (GoogleTest, one executable) and case tests (each
# tests/cases/<name>/run script: runs a small case and checks numbers).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB unitSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*Test.C)
set_source_files_properties(${unitSources} PROPERTIES LANGUAGE CXX)
add_executable(demUnitTests ${unitSources})
target_link_libraries(demUnitTests PRIVATE burdenDEM GTest::gtest_main)
gtest_discover_tests(demUnitTests DISCOVERY_TIMEOUT 60)

file(GLOB caseTests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*/run)
foreach(script ${caseTests})
    get_filename_component(caseDir ${script} DIRECTORY)
    get_filename_component(caseName ${caseDir} NAME)
    add_test(NAME case.${caseName} COMMAND bash ${script})
    set_tests_properties(case.${caseName} PROPERTIES
        ENVIRONMENT "BURDENFOAM_DIR=${PROJECT_SOURCE_DIR}"
        TIMEOUT 1200)
endforeach()
