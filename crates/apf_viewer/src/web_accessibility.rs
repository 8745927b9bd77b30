//! Screen-reader access in the browser. egui builds an AccessKit tree of every widget each pass,
//! but eframe 0.37's web runner drops it ("not currently implemented"), so the page exposes only
//! a canvas. This module mirrors the tree into the page as ARIA elements (a `<button>` per button,
//! a `role="slider"` per slider with its value and range, a text per label), laid over the
//! widgets they stand for, in the tree's reading order. Activating one (a screen reader's click,
//! Enter or Space, the arrow keys on a slider, moving the focus to it) becomes the AccessKit
//! action request that egui's widgets already answer natively: a click, an increment, a focus.
//!
//! The mirror is an egui [`egui::Plugin`]: its output hook reads each pass's tree update and its
//! input hook hands the pending requests to the next pass. The elements take no pointer events,
//! so the mouse and touch still reach the canvas.

use std::cell::RefCell;
use std::collections::HashMap;

use accesskit::{Action, ActionRequest, Node, NodeId, Role, Toggled, TreeId, TreeUpdate};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::Closure;

/// The id of the element that holds the mirror.
pub const MIRROR_ID: &str = "apf_a11y";

/// The container's style: a zero-size box at the page's origin (where the canvas starts), above
/// the canvas, letting every pointer event through, and out of the page's text selection (Ctrl+A
/// selected the mirror's text and the browser painted its blue marks over the canvas).
const CONTAINER_STYLE: &str = "position:fixed;left:0;top:0;width:0;height:0;overflow:visible;\
     pointer-events:none;z-index:1;user-select:none;-webkit-user-select:none";

/// Each element's style besides its place: invisible, but for the focus ring of the keyboard.
const ELEMENT_STYLE: &str = "position:absolute;margin:0;padding:0;border:0;background:transparent;\
     color:transparent;font-size:1px;overflow:hidden;pointer-events:none;white-space:nowrap;";

thread_local! {
    static MIRROR: RefCell<Option<Mirror>> = const { RefCell::new(None) };
}

/// Turns on egui's AccessKit tree and starts mirroring it into the page.
pub fn install(ctx: &egui::Context) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let Ok(container) = document.create_element("div") else {
        return;
    };
    container.set_id(MIRROR_ID);
    let _ = container.set_attribute("style", CONTAINER_STYLE);
    let _ = container.set_attribute("aria-label", "APF Lab controls");
    let _ = container.set_attribute("role", "application");
    let Some(body) = document.body() else {
        return;
    };
    if body.append_child(&container).is_err() {
        return;
    }
    ctx.enable_accesskit();
    MIRROR.with(|mirror| {
        *mirror.borrow_mut() = Some(Mirror {
            document,
            container,
            ctx: ctx.clone(),
            entries: HashMap::new(),
            order: Vec::new(),
            pending: Vec::new(),
        });
    });
    ctx.add_plugin(Bridge);
}

/// The plugin that connects egui's passes to the mirror.
struct Bridge;

impl egui::Plugin for Bridge {
    fn debug_name(&self) -> &'static str {
        "web_accessibility"
    }

    fn input_hook(&mut self, _ctx: &egui::Context, input: &mut egui::RawInput) {
        with_mirror(|mirror| {
            input.events.extend(
                mirror
                    .pending
                    .drain(..)
                    .map(egui::Event::AccessKitActionRequest),
            );
        });
    }

    fn output_hook(&mut self, _ctx: &egui::Context, output: &mut egui::FullOutput) {
        if let Some(update) = &output.platform_output.accesskit_update {
            with_mirror(|mirror| mirror.sync(update));
        }
    }
}

fn with_mirror(f: impl FnOnce(&mut Mirror)) {
    MIRROR.with(|mirror| {
        // A request raised while the mirror is being synced waits for the next pass.
        if let Ok(mut mirror) = mirror.try_borrow_mut()
            && let Some(mirror) = mirror.as_mut()
        {
            f(mirror);
        }
    });
}

/// The mirrored elements and the requests waiting for the next pass.
struct Mirror {
    document: web_sys::Document,
    container: web_sys::Element,
    ctx: egui::Context,
    entries: HashMap<NodeId, Entry>,
    /// The nodes mirrored, in reading order, as last laid out in the container.
    order: Vec<NodeId>,
    pending: Vec<ActionRequest>,
}

/// One mirrored node.
struct Entry {
    element: web_sys::Element,
    kind: Kind,
    /// What its attributes were last set from, so that an unchanged node costs no DOM write.
    signature: String,
    /// The listeners, kept alive as long as the element.
    _listeners: Vec<Closure<dyn FnMut(web_sys::Event)>>,
}

/// How a node is mirrored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// A `<button>` (buttons, toggles, menu items, combo boxes, tabs, links).
    Button,
    /// A focusable element with an ARIA role: check boxes, radio buttons, sliders, drag values,
    /// text inputs.
    Control(&'static str),
    /// A text, read in order.
    Text,
}

impl Kind {
    /// The mirror of a node of `role`; `None` for containers and decorations, whose children
    /// are mirrored in their place.
    fn of(role: Role) -> Option<Self> {
        Some(match role {
            Role::Button
            | Role::DefaultButton
            | Role::ComboBox
            | Role::MenuItem
            | Role::MenuItemCheckBox
            | Role::MenuItemRadio
            | Role::Tab
            | Role::Link
            | Role::DisclosureTriangle => Self::Button,
            Role::CheckBox | Role::Switch => Self::Control("checkbox"),
            Role::RadioButton => Self::Control("radio"),
            Role::Slider => Self::Control("slider"),
            Role::SpinButton => Self::Control("spinbutton"),
            Role::TextInput | Role::MultilineTextInput | Role::SearchInput => {
                Self::Control("textbox")
            }
            Role::ProgressIndicator => Self::Control("progressbar"),
            Role::Label | Role::Heading | Role::Paragraph => Self::Text,
            _ => return None,
        })
    }

    /// Whether its value is a number within a range.
    fn is_range(self) -> bool {
        matches!(self, Self::Control("slider" | "spinbutton" | "progressbar"))
    }
}

impl Mirror {
    /// Brings the elements up to the pass's tree: new nodes get an element, changed ones new
    /// attributes, gone ones are removed, and the order follows the tree.
    fn sync(&mut self, update: &TreeUpdate) {
        let nodes: HashMap<NodeId, &Node> = update.nodes.iter().map(|(id, n)| (*id, n)).collect();
        let Some(root) = update.tree.as_ref().map(|tree| tree.root) else {
            return;
        };
        let order = reading_order(root, &nodes);
        for &id in &order {
            let node = nodes[&id];
            let Some(kind) = Kind::of(node.role()) else {
                continue;
            };
            let signature = signature(node, &nodes);
            if self.entries.get(&id).is_some_and(|e| e.kind != kind) {
                self.remove(id);
            }
            if !self.entries.contains_key(&id) {
                let Some(entry) = self.create(id, kind) else {
                    continue;
                };
                self.entries.insert(id, entry);
            }
            if let Some(entry) = self.entries.get_mut(&id)
                && entry.signature != signature
            {
                apply(&entry.element, kind, node, &nodes);
                entry.signature = signature;
            }
        }
        let mirrored: Vec<NodeId> = order
            .into_iter()
            .filter(|id| self.entries.contains_key(id) && Kind::of(nodes[id].role()).is_some())
            .collect();
        let gone: Vec<NodeId> = self
            .entries
            .keys()
            .filter(|id| !mirrored.contains(id))
            .copied()
            .collect();
        for id in gone {
            self.remove(id);
        }
        if mirrored != self.order {
            // Appending moves an element that is already there: this lays them out in order.
            // A moved element loses the focus, so a screen reader's second arrow key on a
            // slider went to the page: the focus goes back to the element that had it.
            let focused = self
                .document
                .active_element()
                .filter(|element| self.container.contains(Some(element)));
            for id in &mirrored {
                let _ = self.container.append_child(&self.entries[id].element);
            }
            if let Some(element) = focused.and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok())
                && self.document.active_element().as_ref() != Some(element.as_ref())
            {
                let _ = element.focus();
            }
            self.order = mirrored;
        }
    }

    fn remove(&mut self, id: NodeId) {
        if let Some(entry) = self.entries.remove(&id) {
            entry.element.remove();
        }
    }

    /// A new element for node `id`, listening for what activates it.
    fn create(&self, id: NodeId, kind: Kind) -> Option<Entry> {
        let tag = if kind == Kind::Button {
            "button"
        } else {
            "div"
        };
        let element = self.document.create_element(tag).ok()?;
        let mut listeners = Vec::new();
        if kind != Kind::Text {
            let ctx = self.ctx.clone();
            let click = Closure::<dyn FnMut(web_sys::Event)>::new(move |_event: web_sys::Event| {
                request(&ctx, id, Action::Click);
            });
            let ctx = self.ctx.clone();
            let focus = Closure::<dyn FnMut(web_sys::Event)>::new(move |_event: web_sys::Event| {
                request(&ctx, id, Action::Focus);
            });
            let ctx = self.ctx.clone();
            let key = Closure::<dyn FnMut(web_sys::Event)>::new(move |event: web_sys::Event| {
                let Some(event) = event.dyn_ref::<web_sys::KeyboardEvent>() else {
                    return;
                };
                let action = match event.key().as_str() {
                    "ArrowUp" | "ArrowRight" if kind.is_range() => Action::Increment,
                    "ArrowDown" | "ArrowLeft" if kind.is_range() => Action::Decrement,
                    // A <button> turns these into a click itself.
                    "Enter" | " " if kind != Kind::Button => Action::Click,
                    _ => return,
                };
                event.prevent_default();
                request(&ctx, id, action);
            });
            for (name, listener) in [("click", &click), ("focus", &focus), ("keydown", &key)] {
                element
                    .add_event_listener_with_callback(name, listener.as_ref().unchecked_ref())
                    .ok()?;
            }
            listeners.extend([click, focus, key]);
            if let Kind::Control(role) = kind {
                element.set_attribute("role", role).ok()?;
                element.set_attribute("tabindex", "0").ok()?;
            } else {
                element.set_attribute("type", "button").ok()?;
            }
        }
        Some(Entry {
            element,
            kind,
            signature: String::new(),
            _listeners: listeners,
        })
    }
}

/// Queues an action request on node `id` for the next pass, and asks for that pass.
fn request(ctx: &egui::Context, id: NodeId, action: Action) {
    with_mirror(|mirror| {
        mirror.pending.push(ActionRequest {
            action,
            target_tree: TreeId::ROOT,
            target_node: id,
            data: None,
        });
    });
    ctx.request_repaint();
}

/// The nodes under `root`, depth first, in the order of their parents' children (egui's order of
/// creation: top to bottom, left to right within a panel).
fn reading_order(root: NodeId, nodes: &HashMap<NodeId, &Node>) -> Vec<NodeId> {
    let mut order = Vec::with_capacity(nodes.len());
    let mut stack = vec![root];
    while let Some(id) = stack.pop() {
        let Some(node) = nodes.get(&id) else {
            continue;
        };
        if node.is_hidden() {
            continue;
        }
        order.push(id);
        stack.extend(node.children().iter().rev().copied());
    }
    order
}

/// The name a screen reader reads: the label, else the labelling nodes' text, else the value.
fn name(node: &Node, nodes: &HashMap<NodeId, &Node>) -> String {
    if let Some(label) = node.label().filter(|l| !l.is_empty()) {
        return label.to_owned();
    }
    let labelled: Vec<&str> = node
        .labelled_by()
        .iter()
        .filter_map(|id| nodes.get(id))
        .filter_map(|n| n.label().or(n.value()))
        .collect();
    if !labelled.is_empty() {
        return labelled.join(" ");
    }
    node.value().unwrap_or_default().to_owned()
}

/// Everything [`apply`] sets, as one string.
fn signature(node: &Node, nodes: &HashMap<NodeId, &Node>) -> String {
    let bounds = node
        .bounds()
        .map(|b| format!("{:.0},{:.0},{:.0},{:.0}", b.x0, b.y0, b.x1, b.y1))
        .unwrap_or_default();
    format!(
        "{:?}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{}|{bounds}",
        node.role(),
        name(node, nodes),
        node.value(),
        node.numeric_value(),
        node.min_numeric_value(),
        node.max_numeric_value(),
        node.toggled(),
        node.is_disabled(),
    )
}

/// Sets the element's text, ARIA state and place from the node.
fn apply(element: &web_sys::Element, kind: Kind, node: &Node, nodes: &HashMap<NodeId, &Node>) {
    let name = name(node, nodes);
    let set = |attribute: &str, value: Option<String>| {
        let _ = match value {
            Some(value) => element.set_attribute(attribute, &value),
            None => element.remove_attribute(attribute),
        };
    };
    match kind {
        Kind::Text | Kind::Button => element.set_text_content(Some(&name)),
        Kind::Control(_) => set("aria-label", Some(name)),
    }
    if kind.is_range() {
        set("aria-valuenow", node.numeric_value().map(|v| v.to_string()));
        set(
            "aria-valuemin",
            node.min_numeric_value().map(|v| v.to_string()),
        );
        set(
            "aria-valuemax",
            node.max_numeric_value().map(|v| v.to_string()),
        );
        set("aria-valuetext", node.value().map(str::to_owned));
    } else if kind == Kind::Control("textbox") {
        set("aria-valuetext", node.value().map(str::to_owned));
    }
    let toggled = node.toggled().map(|t| {
        match t {
            Toggled::True => "true",
            Toggled::False => "false",
            Toggled::Mixed => "mixed",
        }
        .to_owned()
    });
    let state = if kind == Kind::Button {
        "aria-pressed"
    } else {
        "aria-checked"
    };
    set(state, toggled);
    set(
        "aria-disabled",
        node.is_disabled().then(|| "true".to_owned()),
    );
    let place = node.bounds().map_or_else(String::new, |b| {
        format!(
            "left:{:.1}px;top:{:.1}px;width:{:.1}px;height:{:.1}px;",
            b.x0,
            b.y0,
            (b.x1 - b.x0).max(1.0),
            (b.y1 - b.y0).max(1.0)
        )
    });
    set("style", Some(format!("{ELEMENT_STYLE}{place}")));
}
