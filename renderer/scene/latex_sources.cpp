#include <ndrender/scene/latex_sources.h>
#include <ndrender/scene/latex_text.h>
#include <ndrender/scene/overlay_builder.h>
#include <ndrender/scene/overlay_text.h>

namespace ndr {

namespace {

class Collector {
 public:
  explicit Collector(Overlay& overlay) : overlay_(overlay) {}
  void add(const std::string& text, const SourceLocation& where, const std::string& what,
           bool counter = false) {
    if (!is_latex_text(text, overlay_.latex)) return;
    check_latex_text(text, where, what);
    overlay_.latex_texts.push_back({text, where, what, counter});
  }

 private:
  Overlay& overlay_;
};

// The preamble: at most 40 lines of at most 200 printable characters each.
void check_preamble_lines(const std::string& preamble, const SourceLocation& where) {
  std::size_t start = 0;
  for (int line = 1; start <= preamble.size(); ++line) {
    if (line > 40)
      throw InputError(where, "the LaTeX preamble has more than 40 lines; expected at most 40");
    std::size_t end = preamble.find('\n', start);
    if (end == std::string::npos) end = preamble.size();
    check_overlay_text(std::string_view(preamble).substr(start, end - start), 200, where,
                       "the LaTeX preamble's line " + std::to_string(line));
    start = end + 1;
  }
}

void settings(const OverlayDescription& od, Overlay& ov) {
  if (od.latex) ov.latex = od.latex->value;
  if (od.latex_preamble) {
    check_preamble_lines(od.latex_preamble->value, od.latex_preamble->where);
    check_latex_preamble(od.latex_preamble->value, od.latex_preamble->where);
    ov.latex_preamble = od.latex_preamble->value;
  }
  if (od.font) {
    check_overlay_text(od.font->value, kMaxLabelChars, od.font->where, "the font family");
    if (od.font->value.empty())
      throw InputError(od.font->where,
                       "the font family is empty; expected a family that "
                       "fontconfig knows, e.g. \"DejaVu Serif\" (fc-list : family)");
    ov.font = od.font->value;
    ov.font_where = od.font->where;
  }
}

}  // namespace

void collect_latex_sources(const SceneDescription& d, Scene& scene) {
  Overlay& ov = scene.overlay;
  if (d.overlay) settings(*d.overlay, ov);
  Collector c(ov);
  if (d.overlay && ov.title && d.overlay->title && d.overlay->title->text)
    c.add(ov.title->text, d.overlay->title->text->where, "the title");
  if (d.overlay && ov.counter) {
    const OverlayItemDescription& item = *d.overlay->counter;
    const std::string format = item.format ? item.format->value : "";
    c.add(format, item.format ? item.format->where : item.where, "the counter's format", true);
  }
  if (d.overlay && ov.axes) {
    const OverlayItemDescription& item = *d.overlay->axes;
    for (std::size_t i = 0; i < ov.axes->names.size(); ++i)
      c.add(ov.axes->names[i], item.names ? (*item.names)[i].where : item.where, "the axis name");
  }
  if (d.overlay && ov.color_bar) {
    const OverlayItemDescription& item = *d.overlay->color_bar;
    c.add(ov.color_bar->label, item.label ? item.label->where : item.where,
          "the colour bar's label");
  }
  if (d.overlay && ov.legend) {
    for (const LegendEntry& e : legend_entries(scene)) {
      const ObjectDescription& object = d.objects[static_cast<std::size_t>(e.object)];
      const SourceLocation& where = e.category >= 0 && object.shape.color_by
                                        ? object.shape.color_by->where
                                    : object.name ? object.name->where
                                                  : object.where;
      c.add(e.text, where, "the legend entry");
    }
  }
  for (std::size_t o = 0; o < d.objects.size(); ++o)
    for (const LabelDescription& l : d.objects[o].labels)
      c.add(l.text.value, l.text.where, "the label");
}

}  // namespace ndr
