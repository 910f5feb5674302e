// The game loop (app/run/run_loop_impl.h), [outputs] what a frame writes: curve rows, frames, VTK,
// checkpoints, the progress line.
#include "app/run/run_loop_impl.h"

namespace rockfrac::app {

namespace fs = std::filesystem;
using namespace run_loop_detail;

// The broken state as frame next_frame (the checkpoint keeps next_frame, so a resumed run
// overwrites it).
// The frames before it are drawn first: a failure of theirs is an output error, as always;
// one of this frame's only a note, so that the failure's checkpoint is still written.
void RunLoop::Impl::write_failure_frame(const State& broken) {
  if (renderer) renderer->flush();
  try {
    render_fields(broken, next_frame);
    if (renderer) renderer->flush();
  } catch (const std::exception& e) {
    progress.note("rockfrac run: could not draw the failed state: " + std::string(e.what()));
  }
}

// Curve rows, frames, VTK of the state; then next_frame advances.
void RunLoop::Impl::write_frame() {
  std::string rows;
  for (std::size_t i = curves_written; i < curves.size(); ++i) rows += format_curve_row(curves[i]);
  curves_file.append(rows);
  curves_written = curves.size();
  render_fields(state, next_frame);
  write_vtk_if_due();
  ++next_frame;
}

// The views and the overlay are built here (copies of the state's fields); the drawing thread
// draws them while the next frame's steps run, and hands the images to the writer.
void RunLoop::Impl::render_fields(const State& s, std::int64_t frame) {
  if (!renderer) return;
  const FrameGeometry geometry = frame_geometry(*model, config);
  render::AsyncRenderer::Frame drawn;
  if (config.output.overlay)
    drawn.overlay = run_overlay(
        {config.scenario.name, &config, model.get(), &s, &curves, message, message_error});
  for (std::size_t k = 0; k < config.output.fields.size(); ++k) {
    const RenderField field = config.output.fields[k];
    drawn.views.push_back(field_view(field, *model, s, config.output, geometry));
    render::AsyncFrameWriter::Written to_stream;
    if (animation_stream)
      to_stream = [stream = animation_stream.get(), k, frame](std::string png) {
        stream->add(k, frame, std::move(png));
      };
    drawn.then.push_back([w = writer.get(), path = frame_path(dir, render_field_name(field), frame),
                          to_stream = std::move(to_stream)](render::Image image) mutable {
      w->submit(path.string(), std::move(image), std::move(to_stream));
    });
  }
  renderer->submit(std::move(drawn));
}

void RunLoop::Impl::write_vtk_if_due() {
  const int every = config.output.vtk_every;
  if (every <= 0 || next_frame % every != 0) return;
  prepare_output_folder(dir / "vtk");
  const std::string name = "vtk/" + numbered_file_name("state", next_frame, ".vtu");
  write_file_atomically(dir / name, [&](std::ostream& out) { write_vtu(out, *model, state); });
  std::erase_if(vtk_files, [&](const VtkEntry& e) { return e.file == name; });
  vtk_files.push_back({state.time, name});
  write_file_atomically(dir / "states.pvd", pvd_index(vtk_files));
}

// Every frame drawn, then every file written.
void RunLoop::Impl::flush_frames() {
  try {
    if (renderer) renderer->flush();
    if (writer) writer->flush();
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
}

void RunLoop::Impl::checkpoint() {
  flush_frames();  // the checkpoint claims frames 0 .. next_frame - 1: they must be on disk
  RunCheckpoint ck;
  ck.version = version_text();
  ck.scenario_file = request.scenario_file.string();
  ck.config_toml = dump_config(config);
  ck.specimen_hash = specimen_hash(*model->specimen);
  ck.next_frame = next_frame;
  ck.wall_seconds = wall_seconds();
  ck.sessions = sessions;
  ck.tracker = tracker;
  ck.curves = curves;
  ck.vtk_files = vtk_files;
  ck.state = state;
  write_checkpoint(dir / "checkpoint.bin", ck);
  checkpoint_frame = next_frame;
  last_checkpoint = io.wall_clock();
}

bool RunLoop::Impl::checkpoint_due() const {
  const OutputConfig& o = config.output;
  if (o.checkpoint_every > 0 && next_frame % o.checkpoint_every == 0) return true;
  return o.checkpoint_minutes > 0 && io.wall_clock() - last_checkpoint >= 60 * o.checkpoint_minutes;
}

double RunLoop::Impl::wall_seconds() const { return wall_before + io.wall_clock() - session_start; }

void RunLoop::Impl::report_progress() {
  ProgressSample p;
  p.time = state.time;
  p.expected_end = expected_end_time(config, *model);
  p.frame = next_frame - 1;
  const double elapsed = io.wall_clock() - session_start;
  const double steps = static_cast<double>(state.step - session_first_step);
  if (elapsed > 0 && steps > 0) {
    p.steps_per_second = steps / elapsed;
    const double done = state.time - session_first_time;
    if (p.expected_end > state.time && done > 0)
      p.eta_seconds = (p.expected_end - state.time) / done * elapsed;
  }
  p.peak_stress = tracker.peak.stress;
  const LoadingConfig& l = config.simulation.loading;
  p.may_end_earlier = model->test != LoadingTest::none &&
                      (l.stop_post_peak_fraction > 0 || l.stop_post_peak_strain_ratio > 0);
  progress.update(p);
}

void RunLoop::Impl::set_message(std::string text, bool is_error) {
  message = std::move(text);
  message_error = is_error;
}

}  // namespace rockfrac::app
