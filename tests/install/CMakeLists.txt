# The install and the Debian packages (issue 11): each test installs or packages the build
# tree into a temporary place and uses it from there alone. Domains 165-169 (the dds tests use 171-178).
# every installed program answers --version (installed into a temporary prefix)
add_test(NAME install_every_program_answers_version
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/version_test.sh --install ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
                 ${DOCK_INSTALLED_PROGRAMS})
set_tests_properties(install_every_program_answers_version PROPERTIES TIMEOUT 60 LABELS install)
# every installed program answers --opt=value as --opt value (getopt_long)
add_test(NAME install_every_program_answers_opt_equals_value
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/opt_equals_test.sh ${PROJECT_BINARY_DIR} ${DOCK_INSTALLED_PROGRAMS})
set_tests_properties(install_every_program_answers_opt_equals_value PROPERTIES TIMEOUT 60 LABELS install
                     ENVIRONMENT "CYCLONEDDS_URI=")
# --help-params works wherever --help advertises it
add_test(NAME install_help_params_works_where_advertised
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/help_params_test.sh ${PROJECT_BINARY_DIR} ${DOCK_INSTALLED_PROGRAMS})
set_tests_properties(install_help_params_works_where_advertised PROPERTIES TIMEOUT 60 LABELS install)
# one man page per installed program, rendered without warnings
add_test(NAME install_man_page_per_program_renders
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/man_test.sh ${PROJECT_BINARY_DIR} ${DOCK_INSTALLED_PROGRAMS})
set_tests_properties(install_man_page_per_program_renders PROPERTIES TIMEOUT 60 LABELS install)

# Not in a sanitizer build: its instrumentation embeds source file names (for its reports) and its
# static libraries need the sanitizer runtime in the outside project; what is installed and
# packaged is the normal build, checked in the normal suite.
if(DOCK_SANITIZE)
  return()
endif()
# One prefix (issue 11): the installed headers are dock_*.h, every global symbol of the static
# libraries and every name their headers declare starts with dock_/DOCK_ (Docking_: the IDL's
# types), and each header compiles on its own. The dev component only, in a temporary prefix.
add_test(NAME install_public_names_carry_dock_prefix
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_prefix.py --install ${PROJECT_BINARY_DIR})
set_tests_properties(install_public_names_carry_dock_prefix PROPERTIES TIMEOUT 60 LABELS install)
add_test(NAME install_relocated_consumer_and_case_F
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} 165)
# CYCLONEDDS_URI unset: dock-launch must find its loopback config itself
set_tests_properties(install_relocated_consumer_and_case_F PROPERTIES TIMEOUT 300 LABELS install
                     ENVIRONMENT "CYCLONEDDS_URI=")

# The Debian packages: built in a package build of their own (prefix /usr), extracted and run.
# RUN_SERIAL: its compile must not starve the real-time DDS tests of the 2 cores.
add_test(NAME package_deb_extract_and_run_case_F
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} 166)
set_tests_properties(package_deb_extract_and_run_case_F PROPERTIES TIMEOUT 600 LABELS "install;package" RUN_SERIAL TRUE
                     ENVIRONMENT "CYCLONEDDS_URI=" FIXTURES_SETUP dock_debs)
add_test(NAME package_deb_lintian_no_errors
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lintian_test.sh ${PROJECT_BINARY_DIR}/tests/install/package-build)
set_tests_properties(package_deb_lintian_no_errors PROPERTIES TIMEOUT 300 LABELS "install;package"
                     FIXTURES_REQUIRED dock_debs)

# The units as installed, verified by systemd (issue 10; issue 11 item 3): a DESTDIR install of this
# build, `systemd-analyze verify --root` (any word from it fails), and the unit semantics it does
# not judge (SuccessExitStatus=3, StateDirectory=, no LimitMEMLOCK without a memory lock).
add_test(NAME install_systemd_units_verify
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/systemd_verify.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_systemd_units_verify PROPERTIES TIMEOUT 120 LABELS install)
# The units as installed, hardened: `systemd-analyze security --offline` scores every unit at or
# below 4.0 (each score printed; the units before their hardening scored 8.5 EXPOSED)
add_test(NAME install_systemd_units_security_score
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/systemd_security.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_systemd_units_security_score PROPERTIES TIMEOUT 120 LABELS install)
# One user per role: the installed sysusers.d users (in a private copy of the user database), a
# keystore handed over by `dock-keystore own`: each unit's User= reads its role's key, no other's
add_test(NAME install_units_user_per_role_reads_own_key_only
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/keystore_owners.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(install_units_user_per_role_reads_own_key_only PROPERTIES TIMEOUT 120 LABELS install
                     SKIP_RETURN_CODE 77)
