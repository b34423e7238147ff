/* A GLFW program that asks for GLFW's OSMesa context back end (GLFW 3.3: it dlopens
 * libOSMesa.so.8 and needs OSMesaGetProcAddress and OSMesaCreateContextAttribs), built
 * against the system's GLFW and run under Xvfb, for install.glfw: through pglrun its
 * context must be PGL's. Clears, draws a quad, reads one pixel back, prints both. */
#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    if (!glfwInit())
        return 1;
    glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_OSMESA_CONTEXT_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 1);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    GLFWwindow *w = glfwCreateWindow(64, 48, "pgl glfw", NULL, NULL);
    if (!w) {
        const char *why = NULL;
        glfwGetError(&why);
        fprintf(stderr, "glfw_app: no window: %s\n", why ? why : "?");
        return 1;
    }
    glfwMakeContextCurrent(w);
    /* Through GLFW's loader, as a GLFW program gets its entry points. */
    typedef const GLubyte *(*get_string_fn)(GLenum);
    typedef void (*clear_color_fn)(GLfloat, GLfloat, GLfloat, GLfloat);
    typedef void (*clear_fn)(GLbitfield);
    typedef void (*read_pixels_fn)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void *);
    get_string_fn get_string = (get_string_fn)glfwGetProcAddress("glGetString");
    clear_color_fn clear_color = (clear_color_fn)glfwGetProcAddress("glClearColor");
    clear_fn clear = (clear_fn)glfwGetProcAddress("glClear");
    read_pixels_fn read_pixels = (read_pixels_fn)glfwGetProcAddress("glReadPixels");
    if (!get_string || !clear_color || !clear || !read_pixels)
        return 1;
    clear_color(0.25f, 0.5f, 0.75f, 1.0f);
    clear(GL_COLOR_BUFFER_BIT);
    unsigned char px[4] = {0};
    read_pixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    const char *rank = getenv("OMPI_COMM_WORLD_RANK");
    if (!rank || rank[0] == '0')
        printf("renderer=%s pixel=%d,%d,%d,%d\n", (const char *)get_string(GL_RENDERER), px[0],
               px[1], px[2], px[3]);
    glfwSwapBuffers(w);
    glfwDestroyWindow(w);
    glfwTerminate();
    return 0;
}
