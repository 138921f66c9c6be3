/* occlusion_src.h: Listing 5.3 with its lost braces restored, as a string
 * for the compiler tests (test_check.c, test_emit.c), whose assertions name
 * its lines: keep the text exactly as it is. */
#ifndef TESTS_OCCLUSION_SRC_H
#define TESTS_OCCLUSION_SRC_H

static const char *occlusion_src =
    "#define BIG 1e20\n"
    "color vector2color(vector v) {\n"
    "    return ((color v) + 1) / 2;\n"
    "}\n"
    "surface occlusion (float samples = 16;\n"
    "                   float doBendNormal = 0;)\n"
    "{\n"
    "    normal NN = normalize(N);\n"
    "    vector up = vector(0,1,0);\n"
    "    float sum = 0;\n"
    "    float i;\n"
    "    vector dirsum = 0;\n"
    "    vector side = up ^ NN;\n"
    "    for (i = 0; i < samples; i = i+1) {\n"
    "        float phi = random()*2*PI;\n"
    "        float theta = acos(sqrt(random()));\n"
    "        vector dir = rotate(NN,theta,point(0),side);\n"
    "        dir = rotate(dir,phi,point(0),NN);\n"
    "        point Ph;\n"
    "        normal Nh;\n"
    "        if (rayhittest(P,dir,Ph,Nh) > BIG) {\n"
    "            sum = sum + 1;\n"
    "            dirsum = dirsum + dir;\n"
    "        }\n"
    "    }\n"
    "    sum /= samples;\n"
    "    dirsum = normalize(dirsum);\n"
    "    if (doBendNormal != 0) {\n"
    "        vector bend = dirsum - NN;\n"
    "        Ci = vector2color(bend);\n"
    "    } else {\n"
    "        Ci = sum;\n"
    "    }\n"
    "}\n";

#endif
