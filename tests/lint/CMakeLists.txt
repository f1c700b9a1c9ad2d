# The lint tool (src/lint): one test per warning kind, each asserting the exact
# FILE:LINE:COL: warning: line; no warning for clean objects (a cube, generated shapes);
# exit status, --werror, the summary line and errors. Most tests run build/bin/lint; a few
# call the checks directly, so checks.cpp is compiled in too.
sr_test(lint_test lint_test.cpp ${PROJECT_SOURCE_DIR}/src/lint/checks.cpp)
target_include_directories(lint_test PRIVATE ${PROJECT_SOURCE_DIR}/src/lint)
add_dependencies(lint_test lint sphere donut cylinder check)
