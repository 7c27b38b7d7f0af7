# The MPI distributor, `sixdof montecarlo` and a robust `sixdof optimize` under mpirun (ctest -L mpi), when built with MPI.
# OpenMPI's mpirun needs --allow-run-as-root in CI (root) and --oversubscribe for 2 ranks on a
# machine with fewer free slots.
if(SIXDOF_WITH_MPI)
  add_executable(distributor_mpi_check distributor_mpi_check.cc)
  target_link_libraries(distributor_mpi_check PRIVATE sixdof::sixdof)
  target_include_directories(distributor_mpi_check PRIVATE ${PROJECT_SOURCE_DIR}/src)
  add_test(NAME mpi.distributor
    COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
            $<TARGET_FILE:distributor_mpi_check>)
  set_tests_properties(mpi.distributor PROPERTIES LABELS "unit;mpi" TIMEOUT 300)
  add_test(NAME mpi.montecarlo_same_bytes
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo_mpi_check.sh $<TARGET_FILE:sixdof_cli>
            ${MPIEXEC_EXECUTABLE}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(mpi.montecarlo_same_bytes PROPERTIES LABELS "cli;mpi" TIMEOUT 600)
  add_test(NAME mpi.robust_optimum_same_bytes
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/robust_mpi_check.sh $<TARGET_FILE:sixdof_cli>
            ${MPIEXEC_EXECUTABLE}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(mpi.robust_optimum_same_bytes PROPERTIES LABELS "cli;mpi" TIMEOUT 600)
endif()
