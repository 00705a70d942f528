# Library modules, one folder per stage of the pipeline (docs/architecture.md):
# deck -> model -> element -> assembly -> solve -> analysis -> vbi / passage -> output, with
# core/ under all of them, run/ (reading a deck through every module, the step procedures, the
# driver) over them and cli/ on top. Add a module to its stage's list.
gdr_stage_sources = {
  'core' : ['dist.c', 'error.c', 'memory.c', 'progress.c', 'sha256.c', 'threads.c', 'timing.c', 'version.c'],
  'deck' : ['deck.c', 'params.c', 'std_keywords.c', 'reader.c'],
  'model' : ['model.c', 'dofmap.c'],
  'element' : ['shell.c', 'shell_frame.c', 'shell_material.c', 'shell_strain.c', 'elem_util.c',
               'point.c', 'beam_section.c', 'beam3d.c', 'shell3.c', 'shell8.c'],
  'assembly' : ['assembly.c', 'loads.c'],
  'solve' : ['sparse.c', 'dense.c', 'factor.c', 'supersolve.c', 'eigen.c', 'eigen_block.c',
             'eigen_slepc_none.c'],
  'analysis' : ['static.c', 'static_output.c', 'modal.c', 'modal_output.c', 'modeclass.c', 'modalstress.c', 'plan.c'],
  'vbi' : ['beam.c', 'beam_continuous.c', 'vehicle.c', 'road.c', 'tmd.c', 'vbi.c', 'vbi_deck.c', 'vbi_output.c'],
  'fatigue' : ['rainflow.c', 'fatigue.c'],
  'traffic' : ['traffic.c', 'lorry.c', 'wim.c'],
  'passage' : ['laneload.c', 'lanepath.c', 'deckgeom.c', 'lane_deck.c', 'passage_hist.c', 'passage.c', 'passage_corr.c', 'passage_deck.c', 'sweep_deck.c', 'traffic_deck.c', 'passage_sweep.c', 'sweep_output.c', 'sweep_partial.c', 'fatigue_deck.c', 'passage_fatigue.c', 'passage_output.c', 'fatigue_output.c'],
  'output' : ['file.c', 'resultdir.c', 'manifest.c', 'csv.c', 'vtu.c', 'outsel.c'],
  'run' : ['input.c', 'keywords.c', 'procedure.c', 'run.c'],
  'cli' : ['info.c', 'meshout.c', 'describe.c', 'check.c'],
}
gdr_sources = []
foreach stage, names : gdr_stage_sources
  foreach n : names
    gdr_sources += files(stage / n)
  endforeach
endforeach
gdr_main = files('cli/main.c', 'cli/help.c')
