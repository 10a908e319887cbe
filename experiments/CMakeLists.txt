# sacher::experiments: trainer loop, evaluation, multi-trial runner, report; the `sacher` command.
file(GLOB SACHER_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(sacher_experiments STATIC ${SACHER_EXPERIMENTS_SOURCES})
add_library(sacher::experiments ALIAS sacher_experiments)
target_include_directories(sacher_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sacher_experiments PUBLIC sacher::agents sacher::envs sacher::control sacher::core ${CMAKE_DL_LIBS})
# The report finds scripts/ in the source tree unless SACHER_SCRIPTS_DIR says otherwise.
target_compile_definitions(sacher_experiments PRIVATE SACHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sacher_warnings(sacher_experiments)

# The command line: main.cpp dispatches, one file per subcommand (cli/commands.h).
file(GLOB SACHER_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(sacher ${SACHER_CLI_SOURCES})
target_link_libraries(sacher PRIVATE sacher::experiments CLI11::CLI11)
sacher_warnings(sacher)
