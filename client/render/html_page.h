// A self-contained HTML page (no network: inline SVG, CSS and script) that is also well-formed
// XML (polyglot XHTML), so the same parser that checks the SVG pictures checks the pages.
#ifndef FOOTHOLD_CLIENT_RENDER_HTML_PAGE_H_
#define FOOTHOLD_CLIENT_RENDER_HTML_PAGE_H_

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace foothold::render {

// `body` is markup (escaped by its writer); `script` is JavaScript placed in a CDATA section
// (it must not contain "]]>").
std::string HtmlPage(std::string_view title, std::string_view body, std::string_view script);

// The players' controls (JavaScript): `playerControls(last, tickMs)` wires the button id="play"
// and the range input id="slider" to the page's own show(step), over steps 0..last, one step
// every tickMs while playing. A player's script is this, then its own show().
inline constexpr std::string_view kPlayerControlsScript = R"(
function playerControls(last, tickMs) {
  const slider = document.getElementById('slider');
  const play = document.getElementById('play');
  let timer = null;
  const stop = () => { clearInterval(timer); timer = null; play.textContent = 'play'; };
  slider.addEventListener('input', () => { stop(); show(Number(slider.value)); });
  play.addEventListener('click', () => {
    if (timer !== null) { stop(); return; }
    let step = Number(slider.value);
    if (step >= last) step = 0;
    play.textContent = 'pause';
    timer = setInterval(() => { show(step); if (++step > last) stop(); }, tickMs);
  });
}
)";

// JSON for a script literal: < > & escaped as \u003c \u003e \u0026 (they only occur inside
// JSON strings), so it can close neither the script nor the CDATA section.
std::string ScriptJson(const nlohmann::json& value);

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_HTML_PAGE_H_
