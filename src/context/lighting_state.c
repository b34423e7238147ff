/* Initial lighting and fog state: GL 1.1 tables 6.9 to 6.11 (lighting) and 6.8 (fog).
 *
 * Light 0 differs from the others: its diffuse and specular colours are white, so that
 * enabling GL_LIGHTING and GL_LIGHT0 alone lights a scene; lights 1 to 7 start black. */
#include "context/state.h"

#include <string.h>

static void set4(float v[4], float a, float b, float c, float d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

void pgl_lighting_state_init(pgl_lighting_state *l)
{
    memset(l, 0, sizeof *l);
    for (int i = 0; i < PGL_MAX_LIGHTS; i++) {
        pgl_light *light = &l->light[i];
        const float on = i == 0 ? 1.0f : 0.0f;
        set4(light->ambient, 0.0f, 0.0f, 0.0f, 1.0f);
        set4(light->diffuse, on, on, on, 1.0f);
        set4(light->specular, on, on, on, 1.0f);
        set4(light->position, 0.0f, 0.0f, 1.0f, 0.0f);
        light->spot_direction[2] = -1.0f;
        light->spot_cutoff = 180.0f;
        light->attenuation[0] = 1.0f;
    }
    set4(l->model_ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    for (int f = 0; f < 2; f++) {
        pgl_material *m = &l->material[f];
        set4(m->ambient, 0.2f, 0.2f, 0.2f, 1.0f);
        set4(m->diffuse, 0.8f, 0.8f, 0.8f, 1.0f);
        set4(m->specular, 0.0f, 0.0f, 0.0f, 1.0f);
        set4(m->emission, 0.0f, 0.0f, 0.0f, 1.0f);
        m->color_indexes[1] = m->color_indexes[2] = 1.0f;
    }
    l->color_material_face = GL_FRONT_AND_BACK;
    l->color_material_mode = GL_AMBIENT_AND_DIFFUSE;
}

void pgl_fog_state_init(pgl_fog_state *f)
{
    memset(f, 0, sizeof *f);
    f->mode = GL_EXP;
    f->density = 1.0f;
    f->end = 1.0f;
}
