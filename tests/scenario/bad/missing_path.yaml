# no path section
name: nopath
