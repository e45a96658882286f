# An independent reference in CI (issue 10, item 8): dock-sim against bench/scipy_peer.py, a SciPy
# model written from the contract with no code in common, on 18 cases (16 s idle, 62 s seen on a
# machine loaded 14x): the plant's features, the guided approach, and the paper's case F under both
# readings of its initial conditions (the contract's and the literal x1_0 = -L0, issue 29). The interpreter
# must have SciPy: Debian's /usr/bin/python3 with python3-scipy (scripts/packages/core.txt); a
# python3 first on PATH may not (pyenv). A missing SciPy fails the test: it is no reason to skip.
set(DOCK_SCIPY_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with SciPy for the reference test")
add_test(NAME reference_dock_sim_matches_scipy_peer
         COMMAND ${DOCK_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scipy_reference.py $<TARGET_FILE:dock-sim>
                 ${PROJECT_SOURCE_DIR}/bench/scipy_peer.py ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(reference_dock_sim_matches_scipy_peer PROPERTIES LABELS reference TIMEOUT 240)

# The peer keeps up with dock-sim (issue 29): a parameter --help-params gains fails this test until
# the peer accepts it or lists it as deliberately absent, with the reason (bench/scipy_peer.py ABSENT).
add_test(NAME reference_scipy_peer_knows_every_dock_sim_parameter
         COMMAND ${DOCK_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_peer_params.py $<TARGET_FILE:dock-sim>
                 ${PROJECT_SOURCE_DIR}/bench/scipy_peer.py)
set_tests_properties(reference_scipy_peer_knows_every_dock_sim_parameter PROPERTIES LABELS reference TIMEOUT 60)
