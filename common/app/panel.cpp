#include "app/panel.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "context/context.h"
#include "core/paths.h"
#include "framebuffer/framebuffer.h"
#include "gl/gl.h"

namespace sandbox {
namespace {

constexpr const char* kGlslVersion = "#version 330 core";
constexpr const char* kCjkFont = "/usr/share/fonts/truetype/wqy/wqy-microhei.ttc";
constexpr float kCjkFontPixels = 13.0f;  // ImGui's default font's size
constexpr float kBackgroundAlpha = 0.85f;  // the error overlay's
constexpr float kPanelAlpha = 1.0f;        // opaque: the panel is copied from its cache, not blended
constexpr float kItemWidth = 170.0f;
constexpr float kMargin = 8.0f;
constexpr int kDragStepsPerRange = 200;  // a vec3 drag moves its range in this many pixels
// SANDBOX_PANEL_WIDGETS=FILE writes where each parameter's widget is, once the layout has
// settled (this many frames), for tests that click them: "name x0 y0 x1 y1" in window pixels.
constexpr int kLayoutSettledFrames = 3;
const ImVec4 kErrorColour(1.0f, 0.35f, 0.3f, 1.0f);
const ImVec4 kNoteColour(0.7f, 0.7f, 0.7f, 1.0f);

// As --help shows it (params.cpp), with text in quotes so that an empty one shows.
std::string formatValue(const Params::Value& v) {
    std::ostringstream out;
    if (auto f = std::get_if<float>(&v)) out << *f;
    else if (auto i = std::get_if<int>(&v)) out << *i;
    else if (auto b = std::get_if<bool>(&v)) out << (*b ? "true" : "false");
    else if (auto t = std::get_if<std::string>(&v)) out << '"' << *t << '"';
    else {
        const glm::vec3 c = std::get<glm::vec3>(v);
        out << c.x << "," << c.y << "," << c.z;
    }
    return out.str();
}

void tooltip(const std::string& text) {
    if (!ImGui::IsItemHovered()) return;
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

}  // namespace

Panel::Panel(Context& context, bool visible) : visible_(visible) {
    auto* window = static_cast<GLFWwindow*>(context.nativeWindow());
    if (!window) throw std::logic_error("Panel: the context has no window");
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the panel's place is fixed; no imgui.ini in the working folder
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();
    // The lecture's terms are Chinese: a CJK font (Debian's fonts-wqy-microhei) is merged into
    // the default one, for the common simplified characters; without it they show as '?'.
    if (fileExists(kCjkFont)) {
        io.Fonts->AddFontDefault();
        ImFontConfig merge;
        merge.MergeMode = true;
#if IMGUI_VERSION_NUM >= 19198
        // ImGui 1.92's atlas (19198) loads each glyph when it is first drawn: the whole font, no ranges.
        io.Fonts->AddFontFromFileTTF(kCjkFont, kCjkFontPixels, &merge);
#else
        io.Fonts->AddFontFromFileTTF(kCjkFont, kCjkFontPixels, &merge, io.Fonts->GetGlyphRangesChineseSimplifiedCommon());
#endif
    }
    // After the context's callbacks: ImGui's call them first, then see the event itself.
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init(kGlslVersion);
}

Panel::~Panel() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool Panel::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Panel::wantsText() const { return ImGui::GetIO().WantTextInput; }

PanelRequests Panel::draw(const PanelModel& model, Params& params) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    PanelRequests requests;
    widgetRects_.str("");
    panelList_ = nullptr;
    coveredColumns_ = 0;  // until the panel's window is copied onto the screen
    if (visible_) drawPanel(model, params, requests);
    if (visible_ && ++visibleFrames_ == kLayoutSettledFrames) {
        if (const char* path = std::getenv("SANDBOX_PANEL_WIDGETS"); path && *path) std::ofstream(path) << widgetRects_.str();
    }
    drawErrors(model);
    ImGui::Render();
    render(*ImGui::GetDrawData());
    return requests;
}

namespace {

// The draw data's lists: ImGui 1.89.8 (18973) made ImDrawData::CmdLists an ImVector of its own.
std::vector<ImDrawList*> drawLists(const ImDrawData& all) {
#if IMGUI_VERSION_NUM >= 18973
    return std::vector<ImDrawList*>(all.CmdLists.begin(), all.CmdLists.end());
#else
    return std::vector<ImDrawList*>(all.CmdLists, all.CmdLists + all.CmdListsCount);
#endif
}

// ImGui's draw data with only `lists` of `all`, drawn into the bound framebuffer.
void renderLists(const ImDrawData& all, const std::vector<ImDrawList*>& lists) {
    if (lists.empty()) return;
#if IMGUI_VERSION_NUM >= 18973
    ImDrawData part;  // its own ImVector of lists, filled as ImGui fills one
    part.Valid = all.Valid;
    part.DisplayPos = all.DisplayPos;
    part.DisplaySize = all.DisplaySize;
    part.FramebufferScale = all.FramebufferScale;
    part.OwnerViewport = all.OwnerViewport;
    for (ImDrawList* list : lists) part.AddDrawList(list);
#if IMGUI_VERSION_NUM >= 19198
    part.Textures = nullptr;  // updated once a frame before any part is drawn (updateTextures)
#endif
#else
    ImDrawData part = all;
    std::vector<ImDrawList*> pointers = lists;
    part.CmdLists = pointers.data();
    part.CmdListsCount = int(pointers.size());
    part.TotalVtxCount = part.TotalIdxCount = 0;
    for (const ImDrawList* list : lists) {
        part.TotalVtxCount += list->VtxBuffer.Size;
        part.TotalIdxCount += list->IdxBuffer.Size;
    }
#endif
    ImGui_ImplOpenGL3_RenderDrawData(&part);
}

// ImGui 1.92 (19198, IMGUI_HAS_TEXTURES) creates and updates its textures (the font atlas,
// which grows as glyphs are first drawn) through the renderer. The panel draws a frame in
// parts, so it makes the updates itself, once, before the first part: every texture a draw
// command names then exists.
void updateTextures(const ImDrawData& all) {
#if IMGUI_VERSION_NUM >= 19198
    if (!all.Textures) return;
    for (ImTextureData* texture : *all.Textures)
        if (texture->Status != ImTextureStatus_OK) ImGui_ImplOpenGL3_UpdateTexture(texture);
#else
    (void)all;  // the font texture is made by ImGui_ImplOpenGL3_NewFrame
#endif
}

template <typename T>
void appendBytes(std::string& to, const ImVector<T>& v) {
    to.append(reinterpret_cast<const char*>(v.Data), size_t(v.Size) * sizeof(T));
}

// Everything a list draws: equal signatures draw the same pixels.
std::string signature(const ImDrawList& list) {
    std::string bytes;
    appendBytes(bytes, list.VtxBuffer);
    appendBytes(bytes, list.IdxBuffer);
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
        const ImTextureID texture = cmd.GetTexID();
        bytes.append(reinterpret_cast<const char*>(&cmd.ClipRect), sizeof(cmd.ClipRect));
        bytes.append(reinterpret_cast<const char*>(&texture), sizeof(texture));
        for (unsigned int n : {cmd.VtxOffset, cmd.IdxOffset, cmd.ElemCount})
            bytes.append(reinterpret_cast<const char*>(&n), sizeof(n));
    }
    return bytes;
}

}  // namespace

// Back to front: the lists below the panel's window, the panel's, those above (popups,
// tooltips, the error overlay). llvmpipe draws ImGui's many small blended triangles slowly
// (about 2 ms a frame for the panel at 1280x720), so the panel's window is drawn into a
// texture only when its draw list changes, and copied onto the screen every frame (about
// 0.5 ms): opaque, since a blended copy would cost as much again.
void Panel::render(const ImDrawData& all) {
    updateTextures(all);
    std::vector<ImDrawList*> run;
    for (ImDrawList* list : drawLists(all)) {
        if (list != panelList_) {
            run.push_back(list);
            continue;
        }
        renderLists(all, run);
        run.clear();
        renderPanelFromCache(all);
    }
    renderLists(all, run);
}

void Panel::renderPanelFromCache(const ImDrawData& all) {
    const int width = int(all.DisplaySize.x * all.FramebufferScale.x);
    const int height = int(all.DisplaySize.y * all.FramebufferScale.y);
    if (width <= 0 || height <= 0) return;
    GLint target = 0, viewport[4];
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    glGetIntegerv(GL_VIEWPORT, viewport);
    if (!cache_ || cache_->width() != width || cache_->height() != height) {
        cache_ = std::make_unique<Framebuffer>(width, height, ColorFormat::RGBA8, DepthAttachment::None);
        cachedSignature_.clear();
    }
    std::string drawn = signature(*panelList_);
    if (drawn != cachedSignature_) {
        cache_->bind();
        // Under the window's translucent border: its opaque background, as over the scene.
        const ImVec4 background = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
        const GLfloat opaque[4] = {background.x, background.y, background.z, 1.0f};
        glClearBufferfv(GL_COLOR, 0, opaque);
        renderLists(all, {panelList_});
        cachedSignature_ = std::move(drawn);
    }
    // The panel's rectangle in framebuffer pixels, GL's rows bottom-up.
    const ImVec2 scale = all.FramebufferScale;
    const int x0 = std::max(0, int(panelRect_.x0 * scale.x)), x1 = std::min(width, int(panelRect_.x1 * scale.x));
    const int y0 = std::max(0, height - int(panelRect_.y1 * scale.y)), y1 = std::min(height, height - int(panelRect_.y0 * scale.y));
    const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);  // a blit is scissored
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, cache_->id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target));
    glBlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    coveredColumns_ = x0 == 0 && y0 == 0 && y1 == height ? x1 : 0;
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    if (scissor) glEnable(GL_SCISSOR_TEST);
}

void Panel::drawPanel(const PanelModel& model, Params& params, PanelRequests& requests) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(kX, kY), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(kWidth, io.DisplaySize.y - kY), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(kPanelAlpha);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
    ImGui::Begin(("Lab " + model.lab + "###panel").c_str(), nullptr, flags);
    panelList_ = ImGui::GetWindowDrawList();
    const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    panelRect_ = {at.x, at.y, at.x + size.x, at.y + size.y};
    ImGui::PushItemWidth(kItemWidth);

    ImGui::TextWrapped("%s", model.summary.c_str());
    for (const std::string& file : model.filesToEdit) ImGui::TextWrapped("edit: %s", file.c_str());
    if (!model.check.empty()) ImGui::TextWrapped("%s", model.check.c_str());

    ImGui::Separator();
    ImGui::BeginDisabled(!model.referenceAvailable);
    ImGui::TextUnformatted((std::string("show (") + kShowKeyName + "):").c_str());
    for (int i = 0; i < kShowingCount; ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::RadioButton(showingName(Showing(i)), int(model.showing) == i)) requests.show = i;
    }
    ImGui::EndDisabled();
    ImGui::PushStyleColor(ImGuiCol_Text, kNoteColour);
    if (!model.referenceAvailable)
        ImGui::TextWrapped("no reference here: ./sandbox check N compares yours with the reference images");
    else if (!model.comparison.empty())
        ImGui::TextWrapped("%s", model.comparison.c_str());
    ImGui::PopStyleColor();

    if (ImGui::CollapsingHeader("Views (1-9)", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (size_t i = 0; i < model.views.size(); ++i) {
            const std::string& view = model.views[i];
            const std::string name = view.substr(0, view.find(':'));
            if (ImGui::RadioButton((std::to_string(i + 1) + " " + name).c_str(), i == model.currentView))
                requests.view = int(i);
            tooltip(view);
        }
    }

    if (!params.empty() && ImGui::CollapsingHeader("Parameters (--set)", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const std::string& name : params.names()) drawParam(name, params, requests);
        if (ImGui::Button("defaults")) {
            for (const std::string& name : params.names()) {
                if (params.value(name) == params.defaultValue(name)) continue;
                params.setValue(name, params.defaultValue(name));
                requests.changedParams.push_back(name);
            }
            textBuffers_.clear();
        }
    }

    ImGui::Separator();
    if (ImGui::Button((std::string("reset camera (") + kCameraKeyName + ")").c_str())) requests.resetCamera = true;
    ImGui::SameLine();
    if (ImGui::Button("reload (R)")) requests.reload = true;
    if (ImGui::Button("screenshot (S)")) requests.screenshot = true;
    ImGui::Text("frame %.2f ms (median)", model.frameMs);
    if (!model.notice.empty()) ImGui::TextWrapped("%s", model.notice.c_str());
    if (!model.errors.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
        ImGui::TextWrapped("shader error (below): fix and save the file");
        ImGui::PopStyleColor();
    }
    ImGui::PushStyleColor(ImGuiCol_Text, kNoteColour);
    if (model.draggable.size() > 1) {
        ImGui::TextUnformatted("right-drag turns:");
        for (const std::string& name : model.draggable) {
            ImGui::SameLine();
            if (ImGui::RadioButton(name.c_str(), name == model.dragged)) requests.drag = name;
        }
    }
    if (model.dragged.empty())
        ImGui::TextWrapped("drag: orbit, scroll: zoom, %s: hide this panel, Esc: quit", kHideKeyName);
    else
        ImGui::TextWrapped("drag: orbit, right-drag: turn %s, scroll: zoom, %s: hide this panel, Esc: quit",
                           model.dragged.c_str(), kHideKeyName);
    ImGui::PopStyleColor();

    ImGui::PopItemWidth();
    ImGui::End();
}

void Panel::drawParam(const std::string& name, Params& params, PanelRequests& requests) {
    const Params::Value& value = params.value(name);
    const Params::Range range = params.range(name);
    std::ostringstream help;
    help << params.description(name) << "\ndefault " << formatValue(params.defaultValue(name));
    if (!std::holds_alternative<bool>(value) && !std::holds_alternative<std::string>(value) && !params.isColour(name))
        help << ", range " << range.min << " .. " << range.max;
    Params::Value edited = value;
    bool changed = false;
    if (auto f = std::get_if<float>(&edited)) {
        changed = ImGui::SliderFloat(name.c_str(), f, range.min, range.max, "%.4g");
    } else if (auto i = std::get_if<int>(&edited)) {
        changed = ImGui::SliderInt(name.c_str(), i, int(range.min), int(range.max));
    } else if (auto b = std::get_if<bool>(&edited)) {
        changed = ImGui::Checkbox(name.c_str(), b);
    } else if (auto v = std::get_if<glm::vec3>(&edited)) {
        if (params.isColour(name))
            changed = ImGui::ColorEdit3(name.c_str(), &v->x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
        else
            changed = ImGui::DragFloat3(name.c_str(), &v->x, (range.max - range.min) / kDragStepsPerRange, range.min,
                                        range.max, "%.3g");
    } else {
        std::string& buffer = textBuffers_[name];
        const std::string& text = std::get<std::string>(value);
        const bool entered = ImGui::InputText(name.c_str(), &buffer, ImGuiInputTextFlags_EnterReturnsTrue);
        if (entered) {
            edited = buffer;
            changed = buffer != text;
        } else if (!ImGui::IsItemActive()) {
            buffer = text;  // shows the value again once the field is left
        }
        help << "\n(Enter applies)";
    }
    tooltip(help.str());
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    widgetRects_ << name << ' ' << min.x << ' ' << min.y << ' ' << max.x << ' ' << max.y << '\n';
    if (changed) {
        params.setValue(name, edited);
        requests.changedParams.push_back(name);
    }
}

void Panel::drawErrors(const PanelModel& model) {
    if (model.errors.empty()) return;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(kMargin, io.DisplaySize.y - kMargin), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
    // Height 0: fitted to the text every frame.
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - 2 * kMargin, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(kBackgroundAlpha);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoInputs |
                                   ImGuiWindowFlags_NoFocusOnAppearing;
    ImGui::Begin("###errors", nullptr, flags);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "The last good picture stays until this compiles:");
    for (const std::string& error : model.errors) ImGui::TextColored(kErrorColour, "%s", error.c_str());
    ImGui::PopTextWrapPos();
    ImGui::End();
}

}  // namespace sandbox
