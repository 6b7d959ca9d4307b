# package/deb: packaging/build-deb.sh builds povray-mass_VERSION_ARCH.deb in
# the build tree (a build of its own: ccache makes it quick after this one);
# lintian, file ownership beside Debian's povray, and renders from the
# extracted package (check_deb.py).
add_test(NAME package/deb
         COMMAND ${MASS_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/deb-build ${_povray} ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(package/deb PROPERTIES LABELS package TIMEOUT 1800 SKIP_RETURN_CODE 77 RUN_SERIAL ON)
