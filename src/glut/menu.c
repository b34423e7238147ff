/* GLUT menus. Nothing pops up offscreen: a menu is its list of items, attached to a
 * mouse button of a window, and a choice arrives as an event (PGL_GLUT_EVENTS "menu
 * BUTTON I [J...]": item I of the attached menu, then items of submenus). Choosing runs
 * what freeglut runs around a choice: the menu-status (or menu-state) callback with
 * GLUT_MENU_IN_USE, the chosen menu's callback with that menu current, then
 * GLUT_MENU_NOT_IN_USE. Items are numbered from 1, as glutChangeToMenuEntry takes them. */
#include <stdlib.h>
#include <string.h>

#include "glut/glut_internal.h"
#include "pgl_visibility.h"

static pgl_glut_menu *menu_get(int id)
{
    pgl_glut_state *G = pgl_glut();
    if (id < 1 || id > G->nmenus || G->menus[id - 1].id == 0)
        return NULL;
    return &G->menus[id - 1];
}

static pgl_glut_menu *current_menu(const char *caller)
{
    pgl_glut_menu *m = menu_get(pgl_glut()->current_menu);
    if (!m)
        pgl_glut_warn("%s called with no current menu", caller);
    return m;
}

static char *copy_label(const char *label)
{
    const char *s = label ? label : "";
    char *copy = malloc(strlen(s) + 1);
    if (!copy)
        pgl_glut_fatal("no memory for a menu label");
    return strcpy(copy, s);
}

static pgl_glut_menu *new_menu(void)
{
    pgl_glut_state *G = pgl_glut();
    if (G->nmenus == G->cap_menus) {
        int ncap = G->cap_menus ? G->cap_menus * 2 : 8;
        pgl_glut_menu *grown = realloc(G->menus, (size_t)ncap * sizeof *grown);
        if (!grown)
            pgl_glut_fatal("no memory for a menu");
        G->menus = grown;
        G->cap_menus = ncap;
    }
    pgl_glut_menu *m = &G->menus[G->nmenus];
    memset(m, 0, sizeof *m);
    m->id = ++G->nmenus;
    G->current_menu = m->id;
    return m;
}

PGL_API int glutCreateMenu(void (*callback)(int menu))
{
    pgl_glut_menu *m = new_menu();
    m->callback = callback;
    return m->id;
}

PGL_API int glutCreateMenuUcall(void (*callback)(int menu, void *user_data), void *user_data)
{
    pgl_glut_menu *m = new_menu();
    m->callback_u = callback;
    m->callback_data = user_data;
    return m->id;
}

static void free_items(pgl_glut_menu *m)
{
    for (int i = 0; i < m->count; i++)
        free(m->items[i].label);
    free(m->items);
    m->items = NULL;
    m->count = m->cap = 0;
}

PGL_API void glutDestroyMenu(int menu)
{
    pgl_glut_state *G = pgl_glut();
    pgl_glut_menu *m = menu_get(menu);
    if (!m) {
        pgl_glut_warn("glutDestroyMenu: no menu %d", menu);
        return;
    }
    if (PGL_GLUT_HAS(m, destroy)) {
        const int was = G->current_menu;
        G->current_menu = menu;
        PGL_GLUT_CALL0(m, destroy);
        G->current_menu = was;
        m = menu_get(menu);
        if (!m)
            return;
    }
    free_items(m);
    m->id = 0;
    if (G->current_menu == menu)
        G->current_menu = 0;
    for (int i = 0; i < G->nwindows; i++)
        for (int b = 0; b < 3; b++)
            if (G->windows[i].menu[b] == menu)
                G->windows[i].menu[b] = 0;
}

void pgl_glut_menus_free(void)
{
    pgl_glut_state *G = pgl_glut();
    for (int i = 0; i < G->nmenus; i++)
        free_items(&G->menus[i]);
    free(G->menus);
    G->menus = NULL;
    G->nmenus = G->cap_menus = G->current_menu = 0;
}

PGL_API int glutGetMenu(void)
{
    return menu_get(pgl_glut()->current_menu) ? pgl_glut()->current_menu : 0;
}

PGL_API void glutSetMenu(int menu)
{
    if (menu_get(menu))
        pgl_glut()->current_menu = menu;
    else
        pgl_glut_warn("glutSetMenu: no menu %d", menu);
}

static void add_item(const char *caller, const char *label, int value, int is_submenu)
{
    pgl_glut_menu *m = current_menu(caller);
    if (!m)
        return;
    if (m->count == m->cap) {
        int ncap = m->cap ? m->cap * 2 : 8;
        pgl_glut_item *grown = realloc(m->items, (size_t)ncap * sizeof *grown);
        if (!grown)
            pgl_glut_fatal("no memory for a menu item");
        m->items = grown;
        m->cap = ncap;
    }
    m->items[m->count++] = (pgl_glut_item){copy_label(label), value, is_submenu};
}

PGL_API void glutAddMenuEntry(const char *label, int value)
{
    add_item("glutAddMenuEntry", label, value, 0);
}

PGL_API void glutAddSubMenu(const char *label, int subMenu)
{
    if (!menu_get(subMenu)) {
        pgl_glut_warn("glutAddSubMenu: no menu %d", subMenu);
        return;
    }
    add_item("glutAddSubMenu", label, subMenu, 1);
}

static pgl_glut_item *item_get(const char *caller, int item)
{
    pgl_glut_menu *m = current_menu(caller);
    if (!m)
        return NULL;
    if (item < 1 || item > m->count) {
        pgl_glut_warn("%s: no item %d", caller, item);
        return NULL;
    }
    return &m->items[item - 1];
}

static void change_item(const char *caller, int item, const char *label, int value,
                        int is_submenu)
{
    pgl_glut_item *it = item_get(caller, item);
    if (!it)
        return;
    char *copy = copy_label(label);
    free(it->label);
    *it = (pgl_glut_item){copy, value, is_submenu};
}

PGL_API void glutChangeToMenuEntry(int item, const char *label, int value)
{
    change_item("glutChangeToMenuEntry", item, label, value, 0);
}

PGL_API void glutChangeToSubMenu(int item, const char *label, int value)
{
    if (!menu_get(value)) {
        pgl_glut_warn("glutChangeToSubMenu: no menu %d", value);
        return;
    }
    change_item("glutChangeToSubMenu", item, label, value, 1);
}

PGL_API void glutRemoveMenuItem(int item)
{
    pgl_glut_item *it = item_get("glutRemoveMenuItem", item);
    if (!it)
        return;
    pgl_glut_menu *m = current_menu("glutRemoveMenuItem");
    free(it->label);
    memmove(it, it + 1, (size_t)(m->count - item) * sizeof *it);
    m->count--;
}

static void attach(const char *caller, int button, int menu)
{
    pgl_glut_window *w = pgl_glut_current(caller);
    if (!w)
        return;
    if (button < GLUT_LEFT_BUTTON || button > GLUT_RIGHT_BUTTON) {
        pgl_glut_warn("%s: button %d is not a GLUT button", caller, button);
        return;
    }
    w->menu[button] = menu;
}

PGL_API void glutAttachMenu(int button)
{
    if (current_menu("glutAttachMenu"))
        attach("glutAttachMenu", button, pgl_glut()->current_menu);
}

PGL_API void glutDetachMenu(int button)
{
    attach("glutDetachMenu", button, 0);
}

PGL_API void *glutGetMenuData(void)
{
    pgl_glut_menu *m = current_menu("glutGetMenuData");
    return m ? m->data : NULL;
}

PGL_API void glutSetMenuData(void *data)
{
    pgl_glut_menu *m = current_menu("glutSetMenuData");
    if (m)
        m->data = data;
}

PGL_API void glutMenuDestroyFunc(void (*callback)(void))
{
    pgl_glut_menu *m = current_menu("glutMenuDestroyFunc");
    if (m) {
        m->destroy = callback;
        m->destroy_u = NULL;
    }
}

PGL_API void glutMenuDestroyFuncUcall(void (*callback)(void *), void *user_data)
{
    pgl_glut_menu *m = current_menu("glutMenuDestroyFuncUcall");
    if (m) {
        m->destroy = NULL;
        m->destroy_u = callback;
        m->destroy_data = user_data;
    }
}

static void menu_in_use(pgl_glut_state *G, int status, int x, int y)
{
    if (PGL_GLUT_HAS(G, menu_status))
        PGL_GLUT_CALL(G, menu_status, status, x, y);
    else if (G->menu_state)
        G->menu_state(status);
}

void pgl_glut_menu_choose(pgl_glut_window *w, const pgl_glut_event *ev)
{
    pgl_glut_state *G = pgl_glut();
    const int window = w->id;
    pgl_glut_menu *m = menu_get(w->menu[ev->code]);
    if (!m) {
        pgl_glut_warn("scripted menu choice: no menu on button %d of window %d", ev->code,
                      window);
        return;
    }
    /* Follow the path to the chosen entry. */
    int chosen_menu = m->id, value = 0, found = 0;
    for (int i = 0; i < ev->depth; i++) {
        m = menu_get(chosen_menu);
        if (!m || ev->path[i] > m->count)
            break;
        const pgl_glut_item *it = &m->items[ev->path[i] - 1];
        if (it->is_submenu) {
            chosen_menu = it->value;
            continue;
        }
        found = i == ev->depth - 1;
        value = it->value;
        break;
    }
    if (!found) {
        pgl_glut_warn("scripted menu choice: the items given lead to no entry");
        return;
    }
    menu_in_use(G, GLUT_MENU_IN_USE, ev->x, ev->y);
    m = menu_get(chosen_menu);
    if (m && PGL_GLUT_HAS(m, callback)) {
        const int was = G->current_menu;
        G->current_menu = chosen_menu;
        PGL_GLUT_CALL(m, callback, value);
        if (menu_get(was))
            G->current_menu = was;
    }
    if (pgl_glut_window_get(window))
        pgl_glut_bind(pgl_glut_window_get(window));
    menu_in_use(G, GLUT_MENU_NOT_IN_USE, ev->x, ev->y);
}
