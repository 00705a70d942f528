project('girder', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 0.63',
  default_options : ['c_std=c11', 'warning_level=2', 'buildtype=release', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
add_project_arguments('-D_POSIX_C_SOURCE=200809L', '-Wvla', '-Wshadow',
  '-DGIRDER_VERSION="' + meson.project_version() + '"', language : 'c')

m_dep = cc.find_library('m', required : true)
# CHOLMOD ships no pkg-config file on Debian 12 (SuiteSparse 5.12): find the library directly.
cholmod_dep = declare_dependency(dependencies : [
  cc.find_library('cholmod', has_headers : ['suitesparse/cholmod.h'], required : true),
  cc.find_library('suitesparseconfig', required : true)])
arpack_dep = dependency('arpack')
lapacke_dep = dependency('lapacke')
openblas_dep = dependency('openblas')
check_dep = dependency('check')
omp_dep = dependency('openmp', required : false)
fftw_dep = dependency('fftw3')
threads_dep = dependency('threads')

# The distributed frequency solve (src/solve/eigen_slepc.c, docs/cluster.md): SLEPc and PETSc
# 3.18 with MUMPS, Open MPI, METIS for the partition. Optional: without them eigen_slepc_none.c
# says the path is missing, and the serial build needs none of these packages.
slepc_deps = []
slepc_opt = get_option('slepc')
slepc_dep = dependency('slepc', required : slepc_opt)
petsc_dep = dependency('petsc', required : slepc_opt)
mpi_dep = dependency('mpi', language : 'c', required : slepc_opt)
metis_dep = cc.find_library('metis', has_headers : ['metis.h'], required : slepc_opt)
have_slepc = slepc_dep.found() and petsc_dep.found() and mpi_dep.found() and metis_dep.found()
if have_slepc
  slepc_deps = [slepc_dep, petsc_dep, mpi_dep, metis_dep]
endif

inc = include_directories('include')
inc_private = include_directories('src') # private headers beside their modules: "core/vec3.h"

subdir('src')
subdir('mesh')

libgirder = static_library('girder', gdr_sources, install : true,
  include_directories : [inc, inc_private],
  dependencies : [m_dep, cholmod_dep, arpack_dep, lapacke_dep, openblas_dep, omp_dep, fftw_dep, threads_dep])
girder_dep = declare_dependency(link_with : libgirder, include_directories : inc,
  dependencies : [m_dep, cholmod_dep, arpack_dep, lapacke_dep, openblas_dep, omp_dep, fftw_dep, threads_dep])

girder_exe = executable('girder', gdr_main, dependencies : girder_dep, install : true)
# girder-mpi: the same command with the distributed frequency solve. Its own executable, because
# linking PETSc, SLEPc and Open MPI costs every start 0.1 s and 26 MiB (measured on
# girder --version), which the serial command should not pay; eigen_slepc.c's definitions come
# before libgirder's and replace the stub eigen_slepc_none.c there, as dist_mpi.c's replace
# dist.c (the studies' cases over the ranks).
if have_slepc
  girder_mpi_exe = executable('girder-mpi', gdr_main, 'src/solve/eigen_slepc.c',
                              'src/core/dist_mpi.c',
                              include_directories : [inc, inc_private],
                              dependencies : [girder_dep] + slepc_deps, install : true)
endif

# meson install: the command, its man page (from the keyword tables), the library with its
# headers and a pkg-config file for programs that embed girder
custom_target('man', output : 'girder.1', command : [girder_exe, 'help', '--man'], capture : true,
              install : true, install_dir : get_option('mandir') / 'man1', build_by_default : true)
install_subdir('include/girder', install_dir : get_option('includedir'))
pkg = import('pkgconfig')
pkg.generate(libgirder, name : 'girder', description : 'box girder bridges: shell FE modes, '
             + 'vehicle-bridge interaction, stresses under moving vehicles')

if get_option('fuzz')
  # the fuzz build (tools/fuzz.sh): the library instrumented for coverage, one target
  executable('fuzz_input', 'tests/fuzz/fuzz_input.c', dependencies : girder_dep,
             link_args : ['-fsanitize=fuzzer'])
else
  subdir('tools')
  subdir('tests')
  if have_slepc
    # The distributed solve against the serial one, on one rank and on two (mpirun; as root Open
    # MPI wants the two ALLOW variables, and --oversubscribe lets two ranks share fewer cores).
    slepc_test = executable('test_eigen_slepc', 'tests/solve/test_eigen_slepc.c',
                            'tests/testutil.c', 'src/solve/eigen_slepc.c',
                            include_directories : [inc, inc_private],
                            dependencies : [girder_dep, check_dep] + slepc_deps)
    foreach nr : [1, 2]
      slepc_env = environment({'OMP_THREAD_LIMIT' : '1', 'OPENBLAS_NUM_THREADS' : '1',
                               'OMP_NUM_THREADS' : '1', 'GIRDER_TEST_RANKS' : nr.to_string(),
                               'OMPI_ALLOW_RUN_AS_ROOT' : '1',
                               'OMPI_ALLOW_RUN_AS_ROOT_CONFIRM' : '1',
                               'OMPI_MCA_rmaps_base_oversubscribe' : '1'})
      if nr == 1
        test('eigen_slepc', slepc_test, env : slepc_env, workdir : meson.project_source_root(),
             timeout : 900, suite : 'solve', is_parallel : false)
      else
        mpirun = find_program('mpirun', required : true)
        test('eigen_slepc_2ranks', mpirun, args : ['--oversubscribe', '-n', '2', slepc_test],
             env : slepc_env, workdir : meson.project_source_root(), timeout : 900,
             suite : 'solve', is_parallel : false)
      endif
    endforeach
    # the deck's SOLVER= reaches the distributed path through both commands
    test('solver_deck', find_program('tools/check_solver_deck.sh'),
         args : [meson.project_build_root()], depends : [girder_exe, girder_mpi_exe],
         timeout : 300, suite : 'cli', is_parallel : false)
  endif
  # studies over MPI ranks (mpirun -n 2 and 3) and --resume give the serial files byte for byte,
  # a failing case ends every rank; the serial parts alone without girder-mpi
  studies_deps = [girder_exe]
  if have_slepc
    studies_deps += [girder_mpi_exe]
  endif
  test('studies_mpi', find_program('tools/check_studies_mpi.sh'),
       args : [meson.project_build_root()], depends : studies_deps, timeout : 300,
       suite : 'cli', is_parallel : false)
endif
